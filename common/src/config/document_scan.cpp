#include "document_scan.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <map>
#include <sstream>

namespace fsi::common::config::detail {
namespace {

// Records the mark of the first node event in each document; all other events are ignored.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> marks;

  void OnDocumentStart(const YAML::Mark& mark) override {
    marks.push_back(mark);
    awaiting_first_node_ = true;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { first_node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { first_node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    first_node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    first_node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    first_node(mark);
  }
  void OnMapEnd() override {}

 private:
  // The document-start mark is where the parser stood, which for an implicit document is the
  // end of the previous one; the first node's mark is where the document's text really begins.
  void first_node(const YAML::Mark& mark) {
    if (awaiting_first_node_ && !marks.empty())
      marks.back() = mark;
    awaiting_first_node_ = false;
  }
  bool awaiting_first_node_ = false;
};

// Counts expanded nodes: each node counts one, an alias counts its anchor's expanded size. Open
// collections keep their running count on a stack; an anchored node's size is known when it ends.
class ExpandedCount : public YAML::EventHandler {
 public:
  explicit ExpandedCount(std::size_t limit) : limit_(limit) {}
  AliasExpansion result;

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor, 1); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto it = size_of_anchor_.find(anchor);
    leaf(mark, 0, it == size_of_anchor_.end() ? 1 : it->second);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string&) override {
    leaf(mark, anchor, 1);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open_collection(mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open_collection(mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Open {
    YAML::anchor_t anchor;
    std::size_t nodes;
  };
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, std::size_t nodes) {
    if (anchor != 0)
      size_of_anchor_[anchor] = nodes;
    if (!open_.empty())
      open_.back().nodes = saturated_sum(open_.back().nodes, nodes);
    count_total(nodes, mark);
  }
  // A collection counts itself at its start; its children add to it as they come.
  void open_collection(const YAML::Mark& mark, YAML::anchor_t anchor) {
    open_.push_back({anchor, 1});
    count_total(1, mark);
  }
  void close() {
    const Open done = open_.back();
    open_.pop_back();
    if (done.anchor != 0)
      size_of_anchor_[done.anchor] = done.nodes;
    if (!open_.empty())
      open_.back().nodes = saturated_sum(open_.back().nodes, done.nodes);
  }
  void count_total(std::size_t nodes, const YAML::Mark& mark) {
    result.nodes = saturated_sum(result.nodes, nodes);
    if (result.nodes > limit_ && !result.over_limit) {
      result.over_limit = true;
      result.where = mark;
    }
  }
  static std::size_t saturated_sum(std::size_t a, std::size_t b) {
    return a > static_cast<std::size_t>(-1) - b ? static_cast<std::size_t>(-1) : a + b;
  }
  std::size_t limit_;
  std::vector<Open> open_;
  std::map<YAML::anchor_t, std::size_t> size_of_anchor_;
};

}  // namespace

std::vector<YAML::Mark> scan_document_starts(const std::string& yaml, std::size_t limit) {
  std::istringstream stream(yaml);
  YAML::Parser parser(stream);
  DocumentStarts starts;
  while (starts.marks.size() < limit && parser.HandleNextDocument(starts)) {
  }
  return starts.marks;
}

AliasExpansion count_expanded_nodes(const std::string& yaml, std::size_t limit) {
  std::istringstream stream(yaml);
  YAML::Parser parser(stream);
  ExpandedCount count(limit);
  // One document at most reaches here (scan_document_starts refused a second).
  parser.HandleNextDocument(count);
  return count.result;
}

}  // namespace fsi::common::config::detail
