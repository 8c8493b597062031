#include "fpas/common/names.h"

#include <algorithm>
#include <limits>

namespace fpas {

std::size_t EditDistance(const std::string& a, const std::string& b) {
  // Optimal string alignment: Levenshtein plus adjacent transpositions, over three rows.
  std::vector<std::size_t> row(b.size() + 1), previous_row(b.size() + 1), before_diagonal(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    before_diagonal = previous_row;
    previous_row = row;
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      // Two neighbouring letters swapped ("lable") is one typo, not two.
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) row[j] = std::min(row[j], before_diagonal[j - 2] + 1);
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string LikelyMeant(const std::string& name, const std::vector<std::string>& candidates) {
  if (name.size() < 3) return {};  // one edit turns 'x' into any one-letter key: no real guess
  const std::size_t allowed = std::max<std::size_t>(1, name.size() / 3);
  std::size_t best = std::numeric_limits<std::size_t>::max();
  std::string meant;
  for (const std::string& c : candidates) {
    const std::size_t d = EditDistance(name, c);
    if (d < best && d > 0) best = d, meant = c;
  }
  return best <= allowed ? meant : std::string();
}

std::string DidYouMean(const std::string& name, const std::vector<std::string>& candidates) {
  const std::string meant = LikelyMeant(name, candidates);
  return meant.empty() ? std::string() : " (did you mean '" + meant + "'?)";
}

}  // namespace fpas
