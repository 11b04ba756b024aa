# Lesson 07's exercises: their texts. lesson07.py computes each answer and the wrong values named
# here; {report_step:g} and the other placeholders are its facts(), the report's from the data file.

roll-half-time:
  question: "From the report's rolling-subsidence root λ1 (eq. (37)), how long does that part of the motion
    take to fall to half its amplitude?"
  unit: "s"
  mistakes:
    - sign: "A time to half is positive: solve e^(λt) = 1/2 for t with λ < 0."
    - value: time_constant
      name: "the time constant 1/|λ|"
      hint: "1/|λ| is the time to fall to 1/e (37 %), not to one half."
    - value: log10
      name: "log base 10"
      hint: "Use the natural logarithm: e^(λt) = 1/2 gives t = ln 2 / |λ|."
    - value: table
      name: "the table's rolling root"
      hint: "That is the table's polynomial (the panel's readout); use the report's λ1."
  hint: "A term e^(λt) halves when λt = −ln 2."
  solution: "t½ = ln 2 / |λ1|."

oscillation-period:
  question: "From the report's printed λ3 = R(cos θ + i sin θ) (eq. (38)), what is the period of the
    lateral oscillation?"
  unit: "s"
  rel_tol: 0.005
  mistakes:
    - value: modulus
      name: "2π/R (the modulus, not the imaginary part)"
      hint: "The period comes from the imaginary part ω = R sin θ, not from R."
    - value: real_part
      name: "2π/(R cos θ) (the real part)"
      hint: "R cos θ is the damping σ; the frequency is R sin θ."
    - factor-two: ~
    - value: table
      name: "the table's oscillation"
      hint: "That is the table's polynomial (the panel's readout); use the printed λ3."
  hint: "Write λ3 = σ + iω with ω = R sin θ; the period is 2π/ω."
  solution: "T = 2π/(R sin θ)."

step-error:
  question: "Predict: with a step of {predicted_step:g} s, how large is the largest error in p over the
    first {duration:g} s of the step-by-step integration?"
  unit: "rad/s"
  rel_tol: 0.1
  mistakes:
    - value: report_step
      name: "the error of the {report_step:g} s step"
      hint: "The error shrinks with the step: scale it."
    - value: second_order
      name: "second order (error ∝ h²)"
      hint: "Holding the accelerations constant over a step is a first-order method."
  hint: "A first-order method: the error is proportional to the step."
  solution: "About a quarter of the {report_step:g} s error (error ∝ h)."
