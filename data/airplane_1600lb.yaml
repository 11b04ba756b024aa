# The airplane of NACA Report 560 (R. T. Jones, 1936), "Characteristics of typical
# airplane", and the conditions of its two worked examples. This file is the one source
# of the report's numbers for the whole suite: lib/heaviside/airplane.py reads it with
# yaml.safe_load and checks every field.
#
# Every physical quantity is a mapping {value: ..., unit: ...}.
#
# --- How the garbled table header was decoded -----------------------------------------
# The OCR transcription prints the derivative table's columns as
#     U0 | C_L | L_p | L_r | U0 L_p | N_p | N_r | U0 N_r
# which cannot be right (L_p and N_r would appear twice). The columns were identified from
# the report's own algebra and numbers at U0 = 88.5 ft/s:
#   * Cramer's rule on (32) gives f1(D) = D^3 - N_r D^2 + U0 N_v D and
#     f2(D) = L_r D^2 - U0 L_v D (35). The printed (35a) f1 = D^3 + 0.663 D^2 + 2.04 D and
#     f2 = 1.88 D^2 + 1.11 D then force N_r = -0.663, U0 N_v = 2.04, L_r = 1.88 and
#     U0 L_v = -1.11: so the 6th column is N_r, the 7th U0*N_v, the 3rd L_r and the 4th
#     U0*L_v (a sideslip derivative times U0, not U0 L_p).
#   * The D^3 coefficient of F(D) is -(L_p + N_r) = 3.89 (35a), so L_p = -3.23: 2nd column.
#   * The D^2 coefficient L_p N_r - L_r N_p + U0 N_v = 4.75 needs N_p = -0.301: 5th column.
#   * The constant g (L_v N_r - L_r N_v) = -1.13 then checks all of it at once.
# So the columns are, in order: L_p, L_r, U0*L_v, N_p, N_r, U0*N_v. The v-derivatives are
# tabulated multiplied by U0 (units 1/s^2); heaviside divides by U0 to give L_v, N_v.
#
# --- What the report does not state -------------------------------------------------
# g and the air density are not printed. g = 32.2 ft/s^2 is what (35a) and (55) need
# (g/U0 = 0.339 at 95 ft/s gives 0.111 = 0.339 * 0.327). The density is the standard
# sea-level value 0.002378 slug/ft^3: with it (31) gives L0 = 1.676 (printed 1.68) and
# N0 = -0.2998 (printed -0.301, a 0.4 % slide-rule difference).

airplane:
  name: Typical 2-passenger airplane of NACA Report 560
  type: Monoplane; rectangular, rounded-tip Clark Y wing
  gross_weight: {value: 1600, unit: lb}
  wing_span: {value: 32, unit: ft}
  wing_area: {value: 171, unit: ft^2}
  aspect_ratio: {value: 6, unit: "1"}
  dihedral: {value: 1, unit: deg}
  mk_x2: {value: 1216, unit: slug ft^2}   # rolling moment of inertia, m k_x^2
  mk_z2: {value: 1700, unit: slug ft^2}   # yawing moment of inertia, m k_z^2
  g: {value: 32.2, unit: ft/s^2}
  air_density: {value: 0.002378, unit: slug/ft^3}

# Principal lateral-stability derivatives, per unit inertia as in (30):
# dp/dt = v L_v + p L_p + r L_r + L0, dr/dt = v N_v + p N_p + r N_r + N0.
stability_derivatives:
  - U0: {value: 150, unit: ft/s}
    C_L: {value: 0.35, unit: "1"}
    flaps_down: false
    L_p: {value: -5.44, unit: 1/s}
    L_r: {value: 1.11, unit: 1/s}
    U0_L_v: {value: -2.16, unit: 1/s^2}
    N_p: {value: -0.207, unit: 1/s}
    N_r: {value: -0.913, unit: 1/s}
    U0_N_v: {value: 5.52, unit: 1/s^2}
  - U0: {value: 88.5, unit: ft/s}
    C_L: {value: 1.0, unit: "1"}
    flaps_down: false
    L_p: {value: -3.23, unit: 1/s}
    L_r: {value: 1.88, unit: 1/s}
    U0_L_v: {value: -1.11, unit: 1/s^2}
    N_p: {value: -0.301, unit: 1/s}
    N_r: {value: -0.663, unit: 1/s}
    U0_N_v: {value: 2.04, unit: 1/s^2}
  - U0: {value: 66, unit: ft/s}
    C_L: {value: 1.8, unit: "1"}
    flaps_down: true                  # the table's footnote: "Flaps down"
    L_p: {value: -2.46, unit: 1/s}
    L_r: {value: 2.51, unit: 1/s}
    U0_L_v: {value: -1.66, unit: 1/s^2}
    N_p: {value: -0.310, unit: 1/s}
    N_r: {value: -0.977, unit: 1/s}
    U0_N_v: {value: 1.46, unit: 1/s^2}

# Example I: rolling after a sudden full aileron deflection (30)-(46).
example_I:
  U0: {value: 88.5, unit: ft/s}
  C_L: {value: 1.0, unit: "1"}
  C_l: {value: 0.04, unit: "1"}      # rolling-moment coefficient, applied at t = 0
  C_n: {value: -0.01, unit: "1"}     # adverse yawing-moment coefficient

# Example II: sideslip in a 2-control turn (47)-(57).
example_II:
  U0: {value: 95, unit: ft/s}        # speed that holds altitude at 30 deg bank, C_L = 1
  C_L: {value: 1.0, unit: "1"}
  N_r: {value: -0.712, unit: 1/s}     # (54)
  U0_N_v: {value: 2.40, unit: 1/s^2}  # (54)
  N_p: {value: -0.323, unit: 1/s}     # (54)
  # Bank-angle specification (47): phi = constant + sum of amplitude * cos(frequency t)
  #   phi = 0.327 - 0.262 [cos t + 1/4 cos 2t]
  bank_specification:
    constant: {value: 0.327, unit: rad}
    cosine_terms:
      - amplitude: {value: -0.262, unit: rad}
        frequency: {value: 1, unit: rad/s}
      - amplitude: {value: -0.0655, unit: rad}
        frequency: {value: 2, unit: rad/s}
    maximum_bank: {value: 30, unit: deg}
    duration: {value: 6.283185307179586, unit: s}   # level flight again at t = 2 pi s

# Numbers the report prints as its results, kept here so that notebooks and tests compare
# against one copy. They are the report's values (with its slide-rule rounding and its
# misprints), not values this suite computed.
printed_results:
  example_I:
    L0: 1.68                     # (36)
    N0: -0.301                   # (36)
    f1: [1, 0.663, 2.04, 0]      # (35a), highest power of D first
    f2: [1.88, 1.11, 0]          # (35a)
    F: [1, 3.89, 4.75, 10.33, -1.13]   # (35a)
    lambda_1: -3.41              # (37)
    lambda_2: 0.104              # (37)
    lambda_3_modulus: 1.78       # (38): lambda_3 = 1.78 (cos 1.73 + i sin 1.73)
    lambda_3_angle: 1.73         # (38), radians
    numerator_combined: [1.68, 0.54, 3.09, 0]        # (41): f1 L0 + f2 N0
    lambda_F_prime: [4, 11.67, 9.49, 10.33, 0]       # (41): lambda F'(lambda)
    coefficient_lambda_1: -0.484                     # (42)
    coefficient_lambda_2: 0.277                      # (43)
    numerator_at_lambda_3: {modulus: 3.99, angle: 5.23}    # (44)
    lambda_F_prime_at_lambda_3: {modulus: 40.6, angle: 5.60}  # (45)
    log_coefficient_lambda_3: {real: -2.32, imag: -0.38}   # (46), natural logarithm
    # "Table of values obtained from graphical construction": the lambda_3 + lambda_4 part
    graphical_table:
      t: [0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.5, 2.0]
      value: [0.184, 0.186, 0.166, 0.130, 0.082, -0.030, -0.080, -0.110]
    initial_sum: -0.023          # -0.484 + 0.277 + 0.184
    step_by_step_steps: [0.1, 0.05]   # fig. 6: the two steps (s) of the step-by-step integration
  example_II:
    Y0: {constant: 0.111, cos_t: -0.0888, cos_2t: -0.0222}   # (55)
    N0: {sin_t: -0.0846, sin_2t: -0.0423}                     # (55)
    root_real: -0.356            # (57)
    root_imag: 1.51              # (57)
