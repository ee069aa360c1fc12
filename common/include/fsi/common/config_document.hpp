#pragma once
// A parsed config file (plus its --set overrides), the root Block readers start from, and the
// resolved config (every key read, defaults included) for the log and `config.resolved.yaml`.
//
//   auto doc = config::Document::from_file(cli.config_file, cli.overrides);
//   config::Block root = doc.root("fluid");
//   FluidConfig cfg = read_fluid_config(root);
//   root.finish();                                   // unknown keys -> Error
//   log::info("resolved config:\n", doc.resolved_yaml());
//   run_dir.write_file("config.resolved.yaml", doc.resolved_yaml());
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fsi/common/config_block.hpp"
#include "fsi/common/config_reference.hpp"

namespace fsi::common::config {

namespace detail {
struct Session;
}  // namespace detail

/// @brief One config document: a YAML file, or the empty document of document mode.
class Document {
 public:
  /// @brief Parse `file` and apply `overrides` ("a.b.c=value", list indices allowed:
  ///        "boundary_conditions.0.value=2"; the value is parsed as YAML). Errors: missing or
  ///        unreadable file (names the path), malformed YAML (file:line:column and yaml-cpp's
  ///        message), an override that cannot be applied (names the --set argument).
  static Document from_file(const std::filesystem::path& file,
                            const std::vector<std::string>& overrides = {});

  /// @brief As from_file, for YAML text held in memory; `display_name` stands for the file name.
  static Document from_string(std::string_view yaml, std::string display_name,
                              const std::vector<std::string>& overrides = {});

  /// @brief The empty document of document mode: readers record their keys instead of reading.
  static Document for_reference();

  /// @brief The root block; `name` ("fluid") names it in messages ("unknown key 'x' in 'fluid'").
  ///        Calling it again returns the same block.
  [[nodiscard]] Block root(std::string_view name) const;

  /// @brief The config as read so far, defaults included, as YAML text (keys in reading order).
  ///        Reading it back gives the same config.
  [[nodiscard]] std::string resolved_yaml() const;

  /// @brief Document mode: the keys the reader declared, in reading order, duplicates removed.
  [[nodiscard]] std::vector<KeyReference> reference() const;

  /// @brief The file name used in messages.
  [[nodiscard]] const std::string& file_name() const;

 private:
  explicit Document(std::shared_ptr<detail::Session> session);
  std::shared_ptr<detail::Session> session_;
};

}  // namespace fsi::common::config
