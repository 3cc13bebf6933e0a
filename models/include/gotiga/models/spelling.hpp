#pragma once
// "Did you mean ...": the known name a misspelt one is closest to.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gotiga::models {

// Edits (insertion, deletion, substitution, swap of neighbours) from `a` to `b`.
[[nodiscard]] std::size_t spelling_distance(std::string_view a, std::string_view b);

// The candidate `name` is most likely a misspelling of: at most one edit away
// for names under 6 characters, two otherwise (so that short names such as
// "x" or "id" do not match everything); none if `name` is itself a candidate
// or no candidate is that close. Ties go to the first candidate.
[[nodiscard]] std::optional<std::string> closest_name(std::string_view name,
                                                      const std::vector<std::string_view>& candidates);

}  // namespace gotiga::models
