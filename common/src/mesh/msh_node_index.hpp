#pragma once
// Private to the Gmsh reader: Gmsh node tag -> position in the file's node arrays. Gmsh numbers
// nodes densely (1..N) in practice, so the index is a flat table over [min tag, max tag]; a file
// whose tags are sparse (range above 4x the node count) falls back to a sorted list. Both answer
// find() and visit positions in increasing tag order, which fixes the new node numbering.
#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "fsi/common/error.hpp"

namespace fsi::common::msh {

class NodeTagIndex {
 public:
  NodeTagIndex(const std::vector<std::uint64_t>& tags, const std::string& source) {
    if (tags.empty())
      return;
    const auto [lo, hi] = std::minmax_element(tags.begin(), tags.end());
    min_tag_ = *lo;
    const std::uint64_t range = *hi - *lo + 1;
    dense_ = range <= 4 * static_cast<std::uint64_t>(tags.size()) + 1024;
    if (dense_) {
      table_.assign(range, -1);
      for (std::size_t i = 0; i < tags.size(); ++i) {
        std::int64_t& slot = table_[tags[i] - min_tag_];
        FSI_CHECK(slot < 0, source << ": node tag " << tags[i] << " is defined twice in $Nodes");
        slot = static_cast<std::int64_t>(i);
      }
    } else {
      sorted_.resize(tags.size());
      for (std::size_t i = 0; i < tags.size(); ++i) sorted_[i] = {tags[i], i};
      std::sort(sorted_.begin(), sorted_.end());
      for (std::size_t i = 1; i < sorted_.size(); ++i) {
        FSI_CHECK(sorted_[i].first != sorted_[i - 1].first,
                  source << ": node tag " << sorted_[i].first << " is defined twice in $Nodes");
      }
    }
  }

  /// Position of the node with this tag in the file's node arrays, or -1 when $Nodes lacks it.
  std::int64_t find(std::uint64_t tag) const {
    if (dense_) {
      return tag >= min_tag_ && tag - min_tag_ < table_.size() ? table_[tag - min_tag_] : -1;
    }
    const auto it =
        std::lower_bound(sorted_.begin(), sorted_.end(), std::make_pair(tag, std::size_t{0}));
    return it != sorted_.end() && it->first == tag ? static_cast<std::int64_t>(it->second) : -1;
  }

  /// Call f(position) for every node, in increasing tag order.
  template <class F>
  void for_each_in_tag_order(F&& f) const {
    if (dense_) {
      for (std::int64_t position : table_) {
        if (position >= 0)
          f(static_cast<std::size_t>(position));
      }
    } else {
      for (const auto& [tag, position] : sorted_) f(position);
    }
  }

 private:
  bool dense_ = true;
  std::uint64_t min_tag_ = 0;
  std::vector<std::int64_t> table_;                            // dense: tag - min_tag -> position
  std::vector<std::pair<std::uint64_t, std::size_t>> sorted_;  // sparse: (tag, position)
};

}  // namespace fsi::common::msh
