#pragma once
// One engine with every term type fuzzylite 6 has: the numeric shapes on an input and a
// Mamdani output, the Takagi-Sugeno consequents (Constant, Linear, Function) on a weighted
// output. For tests and the gallery that must show each type.
namespace heed::test {

inline constexpr const char* kEveryTermFll = R"(Engine: every_term
InputVariable: x
  range: 0.000 6.500
  term: A Sigmoid 0.500 -20.000
  term: B ZShape 0.000 1.000
  term: C Ramp 1.000 0.000
  term: D Triangle 0.500 1.000 1.500
  term: E Trapezoid 1.000 1.250 1.750 2.000
  term: F Concave 0.850 0.250
  term: G Rectangle 1.750 2.250 0.800
  term: H Discrete 2.000 0.000 2.250 1.000 2.500 0.500 2.750 1.000 3.000 0.000
  term: I Gaussian 3.000 0.200
  term: J Cosine 3.250 0.650
  term: K GaussianProduct 3.500 0.100 3.300 0.300
  term: L Spike 3.640 1.040
  term: M Bell 4.000 0.250 3.000
  term: N PiShape 4.000 4.500 4.500 5.000
  term: O Binary 5.000 6.500 0.600
  term: P SigmoidDifference 4.750 10.000 30.000 5.250
  term: Q SigmoidProduct 5.250 20.000 -10.000 5.750
  term: R Ramp 5.500 6.500
  term: S SShape 5.500 6.500
  term: T Function exp(-((x - 6) / 0.3)^2)
InputVariable: y
  range: 0.000 1.000
  term: low Triangle 0.000 0.000 1.000
  term: high Triangle 0.000 1.000 1.000
OutputVariable: mamdani
  range: 0.000 6.500
  aggregation: Maximum
  defuzzifier: Centroid 200
  default: nan
  term: D Triangle 0.500 1.000 1.500
  term: I Gaussian 3.000 0.200
  term: S SShape 5.500 6.500
OutputVariable: sugeno
  range: 0.000 10.000
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  term: flat Constant 2.000
  term: plane Linear 0.500 4.000 1.000
  term: curve Function 1 + x * y
RuleBlock: rules
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if x is D or x is E then mamdani is D and sugeno is flat
  rule: if x is H or x is J or x is K then mamdani is I and sugeno is plane
  rule: if x is T and y is high then mamdani is S and sugeno is curve
)";

}  // namespace heed::test
