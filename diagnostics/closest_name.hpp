// "Did you mean ...?": the candidate closest to a misspelt name.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hal {

// Levenshtein distance (insertions, deletions, substitutions), comparing
// ASCII letters case-insensitively.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `name` by edit_distance, if it is close enough to
// be a typo: at a distance of at most max(2, name.size() / 3). The first of
// equally close candidates wins; nullopt when none is close enough.
std::optional<std::string> closest_name(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace hal
