#pragma once
// An option whose value is one of a few words (--order bfs|dfs, ...), read
// one way: Boost.Program_options has no enumerated values.

#include <string>
#include <utility>
#include <vector>

#include "gotiga/cli/command.hpp"
#include "gotiga/models/diagnostics.hpp"

namespace gotiga::cli {

template <typename T>
using Choices = std::vector<std::pair<std::string, T>>;

// The value of option `name` (given, or its default) among `choices`. Throws
// models::InputError "--NAME must be a, b or c, not 'x'".
template <typename T>
T choice(const po::variables_map& vm, const std::string& name, const Choices<T>& choices) {
  const std::string value = vm[name].as<std::string>();
  std::string expected;
  for (std::size_t k = 0; k < choices.size(); ++k) {
    if (choices[k].first == value) return choices[k].second;
    expected += (k == 0 ? "" : k + 1 == choices.size() ? " or " : ", ") + choices[k].first;
  }
  throw models::InputError({}, "--" + name + " must be " + expected + ", not '" + value + "'");
}

}  // namespace gotiga::cli
