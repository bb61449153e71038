// Options that take one of a few words, held as enums: the word is parsed once, at input, and
// named again from the same table, so no string is formatted and parsed back.
#pragma once
#include <cstddef>
#include <string>

#include "hydrofrac/core/error.hpp"

namespace hydrofrac {

template <class E>
struct Choice {
  const char* name;
  E value;
};

template <class E, std::size_t N>
std::string choice_list(const Choice<E> (&choices)[N]) {
  std::string list;
  for (const Choice<E>& c : choices) list += (list.empty() ? "" : ", ") + std::string(c.name);
  return list;
}

// Throws InputError "option -OPTION = TEXT: unknown <what>; available: ..." for a word not in the table.
template <class E, std::size_t N>
E parse_choice(const std::string& option, const std::string& text, const Choice<E> (&choices)[N],
               const char* what = "value") {
  for (const Choice<E>& c : choices)
    if (text == c.name) return c.value;
  throw InputError("option -" + option + " = " + text + ": unknown " + what + "; available: " + choice_list(choices));
}

template <class E, std::size_t N>
const char* choice_name(E value, const Choice<E> (&choices)[N]) {
  for (const Choice<E>& c : choices)
    if (value == c.value) return c.name;
  return "?";
}

}  // namespace hydrofrac
