# Lesson 01's exercises: their texts. lesson01.py computes each answer and the wrong values named
# here; {fast_speed:g} and the other placeholders are its facts(), read from the data file.

steady-roll-fast:
  question: "At {fast_speed:g} ft/s (the table's L_p there, and L0 from (31) with Example I's C_l and C_n),
    what steady roll rate does pure rolling reach? Answer in rad/s, within 2 %."
  unit: "rad/s"
  mistakes:
    - sign: "L_p is negative and L0 positive: the steady roll rate L0/(−L_p) is positive."
    - value: example_speed
      name: "Example I's speed instead of {fast_speed:g} ft/s"
      hint: "That is the value at {example_speed:g} ft/s: take L_p from the {fast_speed:g} ft/s row and
        recompute L0 with (31), where q grows with the square of the speed."
    - value: product
      name: "L0 × L_p instead of L0 / L_p"
      hint: "Set dp/dt = 0 in (58): 0 = p L_p + L0, so p = L0/(−L_p)."
  hint: "Where does dp/dt = 0 in (58)?"
  solution: "p_steady = L0/(−L_p), with L0 = C_l q S b/(m k_x²) at {fast_speed:g} ft/s."

time-to-90-percent:
  question: "At {fast_speed:g} ft/s, how long after the switch-on does p reach 90 % of its steady value?
    Answer in s, within 2 %."
  unit: "s"
  mistakes:
    - sign: "A time after the switch-on is positive."
    - value: time_constant
      name: "the time constant"
      hint: "1/(−L_p) is where p has covered 1 − 1/e = 63 %, not 90 %."
    - value: ninety_percent_left
      name: "e^(L_p t) = 0.9 instead of 0.1"
      hint: "p/p_steady = 1 − e^(L_p t) = 0.9 means e^(L_p t) = 0.1."
    - value: example_speed
      name: "Example I's L_p"
      hint: "Use the damping in roll of the {fast_speed:g} ft/s row."
  hint: "Solve 1 − exp(L_p t) = 0.9 for t."
  solution: "t = ln 10 / (−L_p)."

half-damping:
  question: "Keep Example I's L0 but halve its damping in roll (L_p/2). What is p at t = {probe_time:g} s?
    Answer in rad/s, within 2 %."
  unit: "rad/s"
  mistakes:
    - sign: "The moment is positive and p starts at 0 rising: p({probe_time:g}) is positive."
    - value: full_damping
      name: "the full damping"
      hint: "That is p({probe_time:g}) with the full L_p: use L_p/2 in (66)."
    - value: steady
      name: "the new steady value"
      hint: "That is where p ends up, not where it is at {probe_time:g} s: use (66) at t = {probe_time:g}
        s."
  hint: "Use (66), p = L0/L_p (e^(L_p t) − 1), with L_p replaced by L_p/2 and t = {probe_time:g} s."
  solution: "p = L0/(L_p/2) (exp(L_p/2 · {probe_time:g}) − 1)."
