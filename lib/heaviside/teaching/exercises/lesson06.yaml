# Lesson 06's exercises: their texts. lesson06.py computes each answer and the wrong values named
# here; {gust_n:g} and the other placeholders are its facts(), the exercises' inputs.

gust-peak-time:
  question: "Gust (C) with n = {gust_n:g}/s and m = {gust_m:g}/s: at what time is it strongest?"
  unit: "s"
  mistakes:
    - value: one_exponential
      name: "ln(m/n)/m"
      hint: "Differentiate both exponentials: the second one decays at n + m, not m."
    - value: log10
      name: "log base 10"
      hint: "Use the natural logarithm."
    - sign: "A time after the gust strikes is positive."
  hint: "Set the derivative of e^(−nt)(1 − e^(−mt)) to zero and solve for t."
  solution: "t = ln((n + m)/n)/m."

turn-constant:
  question: "The level turn of (27) with φ_max = {turn_bank_deg:g}° and T = {turn_time:g} s: what is its
    constant term?"
  unit: "rad"
  mistakes:
    - degrees: ~
    - value: half_bank
      name: "φ_max/2"
      hint: "Three conditions fix three numbers: the flat top at T/2 changes the constant."
  hint: "The sympy solution gives the constant as a fraction of φ_max."
  solution: "5/8 φ_max."

steady-yaw-rate:
  question: "In the steady middle of a perfect {steady_bank_deg:g}° turn at Example I's speed, what is the
    yaw rate r by (28)?"
  unit: "rad/s"
  mistakes:
    - value: small_angle
      name: "the small-angle r = gφ/U0"
      hint: "That is the small-angle form; (28) has sin φ."
    - degrees: ~
    - factor-two: ~
  hint: "r = (g/U0) sin φ, g from the data file."
  solution: "r = g sin φ_max / U0."
