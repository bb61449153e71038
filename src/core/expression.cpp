#include "hydrofrac/core/expression.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "hydrofrac/core/error.hpp"

namespace hydrofrac {

// Grouped by stack effect (push one / replace the top / pop two, push one): see effect().
enum class Expression::Op : std::uint8_t {
  Const, X, Y, T,
  Neg, Sqrt, Exp, Log, Abs, Sin, Cos, Tan, Erf, Erfc, Tanh, Floor, Heaviside,
  Add, Sub, Mul, Div, Pow, Min, Max, Atan2,
};

// Recursive descent over the text, emitting postfix code and folding constants as it goes.
class Expression::Parser {
 public:
  Parser(const std::string& text, const std::string& option) : text_(text), option_(option) {}

  Expression run();

  // Executes one instruction on stack[0..n) and returns the new n. Shared by evaluation and constant
  // folding, so a folded constant is bit-identical to what evaluation would have computed.
  static int step(const Instr& in, double* s, int n, double x, double y, double t) {
    switch (in.op) {
      case Op::Const: s[n++] = in.value; break;
      case Op::X: s[n++] = x; break;
      case Op::Y: s[n++] = y; break;
      case Op::T: s[n++] = t; break;
      case Op::Neg: s[n - 1] = -s[n - 1]; break;
      case Op::Sqrt: s[n - 1] = std::sqrt(s[n - 1]); break;
      case Op::Exp: s[n - 1] = std::exp(s[n - 1]); break;
      case Op::Log: s[n - 1] = std::log(s[n - 1]); break;
      case Op::Abs: s[n - 1] = std::fabs(s[n - 1]); break;
      case Op::Sin: s[n - 1] = std::sin(s[n - 1]); break;
      case Op::Cos: s[n - 1] = std::cos(s[n - 1]); break;
      case Op::Tan: s[n - 1] = std::tan(s[n - 1]); break;
      case Op::Erf: s[n - 1] = std::erf(s[n - 1]); break;
      case Op::Erfc: s[n - 1] = std::erfc(s[n - 1]); break;
      case Op::Tanh: s[n - 1] = std::tanh(s[n - 1]); break;
      case Op::Floor: s[n - 1] = std::floor(s[n - 1]); break;
      // NaN stays NaN (here and in min/max) so that the caller's finiteness check still sees it.
      case Op::Heaviside: s[n - 1] = s[n - 1] >= 0 ? 1.0 : s[n - 1] < 0 ? 0.0 : s[n - 1]; break;
      case Op::Add: --n, s[n - 1] += s[n]; break;
      case Op::Sub: --n, s[n - 1] -= s[n]; break;
      case Op::Mul: --n, s[n - 1] *= s[n]; break;
      case Op::Div: --n, s[n - 1] /= s[n]; break;
      case Op::Pow: --n, s[n - 1] = std::pow(s[n - 1], s[n]); break;
      case Op::Min: --n, s[n - 1] = s[n - 1] <= s[n] || std::isnan(s[n - 1]) ? s[n - 1] : s[n]; break;
      case Op::Max: --n, s[n - 1] = s[n - 1] >= s[n] || std::isnan(s[n - 1]) ? s[n - 1] : s[n]; break;
      case Op::Atan2: --n, s[n - 1] = std::atan2(s[n - 1], s[n]); break;
    }
    return n;
  }

  // Change of the stack size: +1, 0 or -1.
  static int effect(Op op) { return op <= Op::T ? 1 : op <= Op::Heaviside ? 0 : -1; }

 private:
  struct Function {
    const char* name;
    Op op;
    int arity;
  };
  static const Function* find_function(const std::string& name);

  void expression();
  void term();
  void unary();
  void power();
  void primary();
  void number();
  void identifier();
  void emit(Op op, double value = 0.0);
  bool accept(char c);
  void expect(char c, const std::string& what);
  char peek();  // next non-blank character, '\0' at the end
  [[noreturn]] void fail(const std::string& what, std::size_t at) const;

  static constexpr int kMaxNesting = 200;  // bounds the recursion on inputs like "((((...))))"
  const std::string& text_;
  const std::string& option_;
  std::size_t pos_ = 0;
  int nesting_ = 0;
  std::vector<Instr> code_;
};

namespace {
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
const char* const kOperand = "expected a number, x, y, t, pi, e, a function or '('";
}  // namespace

const Expression::Parser::Function* Expression::Parser::find_function(const std::string& name) {
  static constexpr Function kFunctions[] = {
      {"sqrt", Op::Sqrt, 1}, {"exp", Op::Exp, 1},   {"log", Op::Log, 1},     {"abs", Op::Abs, 1},
      {"sin", Op::Sin, 1},   {"cos", Op::Cos, 1},   {"tan", Op::Tan, 1},     {"erf", Op::Erf, 1},
      {"erfc", Op::Erfc, 1}, {"tanh", Op::Tanh, 1}, {"floor", Op::Floor, 1}, {"heaviside", Op::Heaviside, 1},
      {"min", Op::Min, 2},   {"max", Op::Max, 2},   {"pow", Op::Pow, 2},     {"atan2", Op::Atan2, 2},
  };
  for (const Function& f : kFunctions)
    if (name == f.name) return &f;
  return nullptr;
}

Expression Expression::Parser::run() {
  if (peek() == '\0') fail("empty expression, " + std::string(kOperand), pos_);
  expression();
  if (peek() != '\0') fail(std::string("unexpected '") + text_[pos_] + "', expected an operator or the end", pos_);

  Expression e;
  e.text_ = text_;
  e.program_ = std::move(code_);
  int depth = 0;
  for (const Instr& in : e.program_) {
    depth += effect(in.op);
    e.max_depth_ = std::max(e.max_depth_, depth);
    e.uses_time_ |= in.op == Op::T;
    e.uses_space_ |= in.op == Op::X || in.op == Op::Y;
  }
  if (e.max_depth_ > kMaxStack)
    fail("too deeply nested: needs " + std::to_string(e.max_depth_) + " stack slots, more than " +
             std::to_string(kMaxStack),
         0);
  return e;
}

// expression := term (('+' | '-') term)*
void Expression::Parser::expression() {
  term();
  for (;;) {
    if (accept('+'))
      term(), emit(Op::Add);
    else if (accept('-'))
      term(), emit(Op::Sub);
    else
      return;
  }
}

// term := unary (('*' | '/') unary)*
void Expression::Parser::term() {
  unary();
  for (;;) {
    if (accept('*'))
      unary(), emit(Op::Mul);
    else if (accept('/'))
      unary(), emit(Op::Div);
    else
      return;
  }
}

// unary := ('-' | '+') unary | power. Every recursion passes through here, so the nesting is bounded here.
void Expression::Parser::unary() {
  if (++nesting_ > kMaxNesting) fail("too deeply nested", pos_);
  if (accept('-'))
    unary(), emit(Op::Neg);
  else if (accept('+'))
    unary();
  else
    power();
  --nesting_;
}

// power := primary ('^' unary)?  The exponent is a unary: right-associative, and 2^-1 is allowed.
void Expression::Parser::power() {
  primary();
  if (accept('^')) unary(), emit(Op::Pow);
}

// primary := number | name | function '(' arguments ')' | '(' expression ')'
void Expression::Parser::primary() {
  const char c = peek();
  if (is_digit(c) || c == '.') return number();
  if (is_letter(c)) return identifier();
  if (accept('(')) {
    expression();
    return expect(')', "missing ')'");
  }
  if (c == '\0') fail(kOperand, pos_);
  fail(std::string("unexpected '") + c + "', " + kOperand, pos_);
}

// Digits, optional fraction, optional exponent; from_chars because strtod would follow the C locale.
void Expression::Parser::number() {
  const std::size_t start = pos_, size = text_.size();
  auto digits = [&] {
    std::size_t count = 0;
    for (; pos_ < size && is_digit(text_[pos_]); ++pos_) ++count;
    return count;
  };
  std::size_t count = digits();
  if (pos_ < size && text_[pos_] == '.') ++pos_, count += digits();
  if (count == 0) fail("expected digits around '.'", start);
  if (pos_ < size && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
    std::size_t p = pos_ + 1;
    if (p < size && (text_[p] == '+' || text_[p] == '-')) ++p;
    if (p < size && is_digit(text_[p])) pos_ = p, digits();  // else the number ends before the 'e'
  }
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text_.data() + start, text_.data() + pos_, value);
  if (ec != std::errc() || end != text_.data() + pos_) fail("number out of range", start);
  emit(Op::Const, value);
}

void Expression::Parser::identifier() {
  const std::size_t start = pos_;
  while (pos_ < text_.size() && (is_letter(text_[pos_]) || is_digit(text_[pos_]))) ++pos_;
  const std::string name = text_.substr(start, pos_ - start);
  if (name == "x" || name == "y" || name == "t") return emit(name == "x" ? Op::X : name == "y" ? Op::Y : Op::T);
  if (name == "pi") return emit(Op::Const, 3.14159265358979323846);
  if (name == "e") return emit(Op::Const, 2.71828182845904523536);

  const Function* f = find_function(name);
  if (!f) {
    if (peek() == '(')
      fail("unknown function '" + name + "', expected sqrt exp log abs sin cos tan erf erfc tanh floor heaviside"
           " min max pow atan2",
           start);
    fail("unknown name '" + name + "', expected x, y, t, pi, e or a function", start);
  }
  expect('(', "expected '(' after " + name);
  const std::string arguments = name + " takes " + std::to_string(f->arity) + " argument" + (f->arity > 1 ? "s" : "");
  expression();
  for (int i = 1; i < f->arity; ++i) {
    expect(',', arguments + ", expected ','");
    expression();
  }
  if (peek() == ',') fail(arguments + ", expected ')'", pos_);
  expect(')', "missing ')' after the arguments of " + name);
  emit(f->op);
}

// Appends an instruction; when all its operands are constants it is executed now instead. The operands of the
// new instruction are the last complete subexpressions, and a subexpression ending in a Const is just that Const.
void Expression::Parser::emit(Op op, double value) {
  const Instr in{op, value};
  const std::size_t operands = effect(op) == 1 ? 0 : effect(op) == 0 ? 1 : 2, size = code_.size();
  bool fold = operands > 0 && size >= operands;
  for (std::size_t i = size - std::min(size, operands); fold && i < size; ++i) fold = code_[i].op == Op::Const;
  if (!fold) return code_.push_back(in);
  double s[2];
  int n = 0;
  for (std::size_t i = size - operands; i < size; ++i) s[n++] = code_[i].value;
  step(in, s, n, 0.0, 0.0, 0.0);
  code_.resize(size - operands + 1);
  code_.back() = Instr{Op::Const, s[0]};
}

char Expression::Parser::peek() {
  while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n' ||
                                 text_[pos_] == '\r'))
    ++pos_;
  return pos_ < text_.size() ? text_[pos_] : '\0';
}

bool Expression::Parser::accept(char c) {
  if (peek() != c) return false;
  ++pos_;
  return true;
}

void Expression::Parser::expect(char c, const std::string& what) {
  if (!accept(c)) fail(what, pos_);
}

void Expression::Parser::fail(const std::string& what, std::size_t at) const {
  std::string message = "option " + option_ + " = \"" + text_ + "\" : " + what + " at character " + std::to_string(at);
  std::replace_if(message.begin(), message.end(), [](char c) { return c >= 0 && c < ' '; }, ' ');  // one line
  throw InputError(message);
}

Expression Expression::parse(const std::string& text, const std::string& option) {
  return Parser(text, option).run();
}

double Expression::operator()(double x, double y, double t) const noexcept {
  double stack[kMaxStack];
  int n = 0;
  for (const Instr& in : program_) n = Parser::step(in, stack, n, x, y, t);
  return n > 0 ? stack[0] : 0.0;
}

}  // namespace hydrofrac
