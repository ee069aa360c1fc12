#pragma once
/// @file
/// @brief The config layer in one include: Document (file + --set overrides), Block/Key (typed,
///        validated, self-documenting reading), Schema and reference_markdown (docs/config.md).
#include <string_view>
#include <type_traits>

#include "fsi/common/config_block.hpp"
#include "fsi/common/config_document.hpp"
#include "fsi/common/config_reference.hpp"

namespace fsi::common::config {

/// @brief Run `reader(root)` on `doc`'s root block named `root_name`, then Block::finish() so that
///        unknown keys are reported; returns what the reader returns.
template <class Reader>
auto read(const Document& doc, std::string_view root_name, Reader&& reader)
    -> std::invoke_result_t<Reader&, Block&> {
  Block root = doc.root(root_name);
  if constexpr (std::is_void_v<std::invoke_result_t<Reader&, Block&>>) {
    reader(root);
    root.finish();
  } else {
    auto result = reader(root);
    root.finish();
    return result;
  }
}

}  // namespace fsi::common::config
