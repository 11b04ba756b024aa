# Lesson 09's exercises: their texts. lesson09.py computes each answer and the wrong values named
# here; {turn_bank_deg:g} and {turn_time:g} are its facts(), the inputs of exercise 3.

template-wing-loading:
  question: "Load your copy of the template. What is its wing loading W/S?"
  unit: "lb/ft²"
  rel_tol: 0.01
  mistakes:
    - value: mass
      name: "the mass per area"
      hint: "W is the weight, a force in lb: use airplane.gross_weight, not the mass in slugs."
    - value: upside_down
      name: "S/W"
      hint: "Weight over area, not area over weight."
  hint: "airplane.gross_weight is W in lbf, airplane.wing_area is S in ft²."
  solution: "W/S = airplane.gross_weight / airplane.wing_area."

template-dutch-roll-damping:
  question: "At the template's first flight condition, what is the damping ratio of the lateral
    (Dutch-roll) oscillation, side force included?"
  mistakes:
    - value: no_side_force
      name: "the side force left out"
      hint: "That is the damping without Y_v: the template gives a side force; keep it in the quartic (or
        in the state matrix)."
    - sign: "A decaying oscillation has a positive damping ratio ζ = -σ/|λ|."
  hint: "Find the complex pair σ ± iω of F(D) = 0; ζ = -σ / √(σ² + ω²) (Mode.damping_ratio)."
  solution: "The lateral oscillation's Mode.damping_ratio, from the quartic with side force."

navion-fast-turn-sideslip:
  question: "The Navion at cruise banks to {turn_bank_deg:g}° and back in a 2-control turn of T =
    {turn_time:g} s, side force included. What is the largest sideslip during the turn, with its sign?"
  unit: "deg"
  rel_tol: 0.03
  mistakes:
    - value: no_side_force
      name: "the side force left out"
      hint: "That is the report's (49) without side force: pass side_force=True."
    - sign: "Keep the sign of the sideslip: which way does the nose lag the turn?"
  hint: "any_airplane.turn(airplane, U0, {turn_bank_deg:g}, {turn_time:g},
    side_force=True).sideslip_angle(t) on a fine grid over 0 ≤ t ≤ {turn_time:g} s, in degrees."
  solution: "The value of largest magnitude of np.degrees(sideslip_angle(t)) for 0 ≤ t ≤ T."
