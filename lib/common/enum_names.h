// A closed set of choices is an enum with one table of the names files use for it: the
// scenario loader reads a name through the table, the resolved-scenario writer writes it back
// through the same table, so the two cannot disagree. The table's order is the order error
// messages list the choices in.
//   inline constexpr EnumName<Mode> kModeNames[] = {{Mode::kFixed, "fixed"}, {Mode::kConfiguration, "configuration"}};
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "common/errors.h"

namespace xstiff {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

// The name of `value`; every enumerator must be in the table.
template <class E, std::size_t N>
const char* NameOf(const EnumName<E> (&names)[N], E value) {
  for (const EnumName<E>& entry : names) {
    if (entry.value == value) return entry.name;
  }
  const bool enumerator_in_its_table = false;
  XSTIFF_CHECK(enumerator_in_its_table);
  return "";
}

// The names in table order.
template <class E, std::size_t N>
std::vector<std::string> NamesOf(const EnumName<E> (&names)[N]) {
  std::vector<std::string> out;
  for (const EnumName<E>& entry : names) out.push_back(entry.name);
  return out;
}

// The enumerator named `name`, false if there is none.
template <class E, std::size_t N>
bool FromName(const EnumName<E> (&names)[N], const std::string& name, E& value) {
  for (const EnumName<E>& entry : names) {
    if (name == entry.name) {
      value = entry.value;
      return true;
    }
  }
  return false;
}

}  // namespace xstiff
