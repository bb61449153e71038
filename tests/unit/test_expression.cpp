// Scene-file formulas in x, y, t: grammar, functions, constant folding and error messages.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "hydrofrac/core/error.hpp"
#include "hydrofrac/core/expression.hpp"

using namespace hydrofrac;

namespace {
constexpr double kTol = 1e-14;

double eval(const std::string& text, double x = 0.0, double y = 0.0, double t = 0.0) {
  return Expression::parse(text, "-test_option")(x, y, t);
}

// The InputError message for text, or "" when it parses.
std::string error_of(const std::string& text) {
  try {
    Expression::parse(text, "-flow_aperture");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Expression, PrecedenceAndAssociativity) {
  EXPECT_NEAR(eval("2+3*4"), 14.0, kTol);
  EXPECT_NEAR(eval("2^3^2"), 512.0, kTol);
  EXPECT_NEAR(eval("-2^2"), -4.0, kTol);
  EXPECT_NEAR(eval("(-2)^2"), 4.0, kTol);
  EXPECT_NEAR(eval("(1+2)*3"), 9.0, kTol);
  EXPECT_NEAR(eval("1e-3*2"), 2e-3, kTol);
  EXPECT_NEAR(eval("10-4-3"), 3.0, kTol);
  EXPECT_NEAR(eval("64/4/2"), 8.0, kTol);
  EXPECT_NEAR(eval("2^-1"), 0.5, kTol);
  EXPECT_NEAR(eval("2*-3"), -6.0, kTol);
  EXPECT_NEAR(eval("--2"), 2.0, kTol);
  EXPECT_NEAR(eval("+5 - +2"), 3.0, kTol);
  EXPECT_NEAR(eval("  1 +\t2 * ( 3 - 1 ) "), 5.0, kTol);
}

TEST(Expression, Numbers) {
  EXPECT_NEAR(eval("1"), 1.0, kTol);
  EXPECT_NEAR(eval("1.5"), 1.5, kTol);
  EXPECT_NEAR(eval(".5"), 0.5, kTol);
  EXPECT_NEAR(eval("2."), 2.0, kTol);
  EXPECT_NEAR(eval("2E+6"), 2e6, 1e-9);
  EXPECT_NEAR(eval("2.5e-3"), 2.5e-3, kTol);
  EXPECT_NEAR(eval("1e3-1"), 999.0, kTol);
  EXPECT_NEAR(eval("pi"), M_PI, kTol);
  EXPECT_NEAR(eval("e"), M_E, kTol);
  EXPECT_NEAR(eval("2*e"), 2 * M_E, kTol);
}

TEST(Expression, FunctionsMatchCmath) {
  for (double v : {0.3, 1.7, 12.25}) {
    const std::string a = "(" + std::to_string(v) + ")";
    const double u = std::stod(std::to_string(v));  // the value the text really holds
    EXPECT_NEAR(eval("sqrt" + a), std::sqrt(u), kTol);
    EXPECT_NEAR(eval("log" + a), std::log(u), kTol);
  }
  for (double u : {-0.8, 0.0, 0.3, 1.7}) {
    // Pass the point through x so the text need not spell it exactly.
    EXPECT_NEAR(eval("exp(x)", u), std::exp(u), kTol * std::exp(u));
    EXPECT_NEAR(eval("abs(x)", u), std::fabs(u), kTol);
    EXPECT_NEAR(eval("sin(x)", u), std::sin(u), kTol);
    EXPECT_NEAR(eval("cos(x)", u), std::cos(u), kTol);
    EXPECT_NEAR(eval("tan(x)", u), std::tan(u), kTol);
    EXPECT_NEAR(eval("erf(x)", u), std::erf(u), kTol);
    EXPECT_NEAR(eval("erfc(x)", u), std::erfc(u), kTol);
    EXPECT_NEAR(eval("tanh(x)", u), std::tanh(u), kTol);
    EXPECT_NEAR(eval("floor(x)", u), std::floor(u), kTol);
    EXPECT_NEAR(eval("heaviside(x)", u), u >= 0 ? 1.0 : 0.0, 0.0);
    EXPECT_NEAR(eval("min(x, y)", u, 0.5), std::min(u, 0.5), kTol);
    EXPECT_NEAR(eval("max(x, y)", u, 0.5), std::max(u, 0.5), kTol);
    EXPECT_NEAR(eval("pow(y, x)", u, 2.5), std::pow(2.5, u), kTol * 10);
    EXPECT_NEAR(eval("atan2(x, y)", u, -0.5), std::atan2(u, -0.5), kTol);
  }
  EXPECT_NEAR(eval("heaviside(-1e-300)"), 0.0, 0.0);
  EXPECT_NEAR(eval("sqrt(16) + log(e^2) + abs(-3)"), 9.0, kTol);
}

TEST(Expression, VariablesXYT) {
  const Expression aperture = Expression::parse("1e-3 - 2e-9*sqrt(t)*(1e6 - x^2)", "-flow_aperture");
  const Expression pressure =
      Expression::parse("1.2e6*(1 - x/1000)*erfc(y/(2*sqrt(2.2e-5*t)))", "-flow_boundary_pressure");
  for (double x : {0.0, 250.0, -700.0})
    for (double y : {0.01, 0.5})
      for (double t : {1.0, 3600.0}) {
        const double a = 1e-3 - 2e-9 * std::sqrt(t) * (1e6 - x * x);
        const double p = 1.2e6 * (1 - x / 1000) * std::erfc(y / (2 * std::sqrt(2.2e-5 * t)));
        EXPECT_NEAR(aperture(x, y, t), a, 1e-15);
        EXPECT_NEAR(pressure(x, y, t), p, 1e-8);
      }
  EXPECT_NEAR(eval("x + 10*y + 100*t", 1, 2, 3), 321.0, kTol);
  EXPECT_TRUE(aperture.depends_on_time());
  EXPECT_FALSE(aperture.is_constant());
  EXPECT_EQ(aperture.text(), "1e-3 - 2e-9*sqrt(t)*(1e6 - x^2)");
}

TEST(Expression, ConstantFolding) {
  const Expression c = Expression::parse("2*pi*3", "-o");
  EXPECT_EQ(c.program_size(), 1u);
  EXPECT_EQ(c.stack_depth(), 1);
  EXPECT_TRUE(c.is_constant());
  EXPECT_FALSE(c.depends_on_time());
  EXPECT_NEAR(c(5, 6, 7), 6 * M_PI, kTol);

  EXPECT_EQ(Expression::parse("-2^2 + sqrt(4)*max(1, 3)", "-o").program_size(), 1u);
  const Expression space = Expression::parse("x*(2*pi) + sqrt(2)", "-o");  // x 6.28 * 1.41 +
  EXPECT_EQ(space.program_size(), 5u);
  EXPECT_FALSE(space.is_constant());
  EXPECT_FALSE(space.depends_on_time());
  EXPECT_NEAR(space(1, 0, 0), 2 * M_PI + std::sqrt(2.0), kTol);

  const Expression time = Expression::parse("0*t", "-o");  // t is still there: no algebraic simplification
  EXPECT_TRUE(time.depends_on_time());
  EXPECT_FALSE(time.is_constant());

  const Expression zero;
  EXPECT_EQ(zero(1, 2, 3), 0.0);
  EXPECT_TRUE(zero.is_constant());
  EXPECT_FALSE(zero.depends_on_time());
}

TEST(Expression, IeeeInfinityAndNaN) {
  // t = 0: the diffusion length is 0, y/0 = inf and erfc(inf) = 0.
  const Expression front = Expression::parse("erfc(y/(2*sqrt(0*t)))", "-o");
  EXPECT_NEAR(front(0.0, 0.1, 0.0), 0.0, 0.0);
  EXPECT_TRUE(std::isinf(eval("1/x", 0.0)));
  EXPECT_TRUE(std::isnan(eval("sqrt(x)", -1.0)));
  EXPECT_TRUE(std::isnan(eval("max(sqrt(x), 1)", -1.0)));
  EXPECT_TRUE(std::isnan(eval("min(1, sqrt(x))", -1.0)));
  EXPECT_TRUE(std::isnan(eval("heaviside(sqrt(x))", -1.0)));
}

TEST(Expression, ErrorMessages) {
  struct Case {
    const char* text;
    const char* expected;
  };
  const Case cases[] = {
      {"", "empty expression"},
      {"   ", "empty expression"},
      {"1+", "expected a number, x, y, t, pi, e, a function or '(' at character 2"},
      {"(1", "missing ')' at character 2"},
      {"1e-3*(1-x", "missing ')' at character 9"},
      {"foo(2)", "unknown function 'foo'"},
      {"foo", "unknown name 'foo'"},
      {"sqrt(1,2)", "sqrt takes 1 argument, expected ')' at character 6"},
      {"1 2", "unexpected '2', expected an operator or the end at character 2"},
      {"x^", "at character 2"},
      {"max(1)", "max takes 2 arguments, expected ',' at character 5"},
      {"sqrt 2", "expected '(' after sqrt at character 5"},
      {"1)", "unexpected ')'"},
      {"2*.", "expected digits around '.' at character 2"},
      {"1e999", "number out of range at character 0"},
      {"3 $ 4", "unexpected '$'"},
      {"X", "unknown name 'X'"},
  };
  for (const Case& c : cases) {
    const std::string message = error_of(c.text);
    SCOPED_TRACE(c.text);
    EXPECT_NE(message.find("option -flow_aperture = \"" + std::string(c.text) + "\" : "), std::string::npos) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  EXPECT_EQ(error_of("1e-3*(1-x"), "option -flow_aperture = \"1e-3*(1-x\" : missing ')' at character 9");
}

TEST(Expression, NestingLimits) {
  const std::string deep = std::string(1000, '(') + "1" + std::string(1000, ')');
  EXPECT_NE(error_of(deep).find("too deeply nested"), std::string::npos);
  std::string tower = "x";
  for (int i = 0; i < Expression::kMaxStack; ++i) tower += "^x";  // right-associative: one slot per x
  EXPECT_NE(error_of(tower).find("too deeply nested"), std::string::npos);
  const Expression fits = Expression::parse(std::string(100, '(') + "x" + std::string(100, ')'), "-o");
  EXPECT_EQ(fits(3, 0, 0), 3.0);
}
