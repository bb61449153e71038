// Space/time functions given in scene files, e.g. an aperture "1e-3 - 2e-9*sqrt(t)*(1e6 - x^2)".
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace hydrofrac {

// A formula in x, y (m) and t (s), compiled once to postfix code so that evaluation in inner loops is cheap,
// allocation-free and deterministic.
// Grammar: numbers (1, .5, 2E+6), + - * / ^ (right-associative, binds tighter than unary minus: -2^2 = -4),
// unary + -, parentheses, pi, e; functions sqrt exp log abs sin cos tan erf erfc tanh floor heaviside
// (1 for x >= 0, else 0) and, of two arguments, min max pow atan2.
// Arithmetic is plain IEEE (1/0 = inf, NaN propagates): callers check that results are finite.
class Expression {
 public:
  static constexpr int kMaxStack = 64;  // evaluation stack slots; parse() rejects formulas that need more

  Expression() = default;  // evaluates to 0
  // Throws InputError, one line: option <option> = "<text>" : <what was expected> at character <n>,
  // where n is the number of characters before the problem (0 = the start).
  static Expression parse(const std::string& text, const std::string& option);

  double operator()(double x, double y, double t) const noexcept;
  bool depends_on_time() const { return uses_time_; }  // true if t appears
  bool is_constant() const { return !uses_time_ && !uses_space_; }
  const std::string& text() const { return text_; }
  // Size of the compiled program and the stack it needs, after constant folding (for tests and diagnostics).
  std::size_t program_size() const { return program_.size(); }
  int stack_depth() const { return max_depth_; }

 private:
  enum class Op : std::uint8_t;  // defined in expression.cpp
  struct Instr {
    Op op;
    double value;  // the number pushed by Op::Const
  };
  class Parser;

  std::vector<Instr> program_;  // postfix; empty evaluates to 0
  std::string text_ = "0";
  int max_depth_ = 0;
  bool uses_time_ = false, uses_space_ = false;
};

}  // namespace hydrofrac
