#pragma once
// "Did you mean": the name a misspelt key, flag or command was probably meant to be.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace illum {

// Levenshtein's distance: the fewest insertions, deletions and substitutions.
size_t editDistance(std::string_view a, std::string_view b);

// Of `names`, the one nearest `name` ignoring case, if close enough to be a misspelling
// of it (at most 1 edit for a name of up to 4 letters, else 2); empty if none is.
std::string_view nearestName(const std::string& name,
                             const std::vector<std::string_view>& names);

}  // namespace illum
