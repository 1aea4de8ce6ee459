#include "hexapod/io/yaml_aliases.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <sstream>
#include <vector>

#include "hexapod/io/input_error.hpp"
#include "hexapod/io/quoted.hpp"

namespace hexapod::io {
namespace {

std::string place(const std::string& file, const YAML::Mark& mark) {
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

// The parser's events of one document: the size of every node (itself and all below it, aliases
// expanded), per anchor once its node is complete.
class AliasCounter : public YAML::EventHandler {
 public:
  explicit AliasCounter(const std::string& file) : file_(file) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnAnchor(const YAML::Mark&, const std::string& name) override { pending_name_ = name; }
  void OnNull(const YAML::Mark&, YAML::anchor_t anchor) override { leaf(anchor); }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                const std::string&) override {
    leaf(anchor);
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(anchor);
  }
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapEnd() override { close(); }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const std::string alias = "*" + clipped(names_[anchor]);
    const auto size = sizes_.find(anchor);
    if (size == sizes_.end())
      throw InputError(place(file_, mark) + ": " + alias +
                       " is inside the node of its own anchor: a node cannot contain itself");
    repeated_ += size->second;
    if (repeated_ > kMaxAliasNodes)
      throw InputError(place(file_, mark) + ": too many aliases: with " + alias +
                       " here they repeat more than " + std::to_string(kMaxAliasNodes) +
                       " nodes, the most a YAML input may repeat");
    add(size->second);
  }

 private:
  struct Open {
    YAML::anchor_t anchor;
    std::size_t size;
  };

  void name(YAML::anchor_t anchor) {
    if (anchor != YAML::NullAnchor) names_[anchor] = pending_name_;
  }
  void add(std::size_t size) {
    if (!open_.empty()) open_.back().size += size;
  }
  void leaf(YAML::anchor_t anchor) {
    name(anchor);
    if (anchor != YAML::NullAnchor) sizes_[anchor] = 1;
    add(1);
  }
  void open(YAML::anchor_t anchor) {
    name(anchor);
    open_.push_back({anchor, 1});
  }
  void close() {
    const Open done = open_.back();
    open_.pop_back();
    if (done.anchor != YAML::NullAnchor) sizes_[done.anchor] = done.size;
    add(done.size);
  }

  const std::string& file_;
  std::string pending_name_;
  std::map<YAML::anchor_t, std::string> names_;
  std::map<YAML::anchor_t, std::size_t> sizes_;  // complete nodes only
  std::vector<Open> open_;
  std::size_t repeated_ = 0;  // nodes repeated through aliases so far
};

}  // namespace

void check_aliases(const std::string& text, const std::string& display_name) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  AliasCounter counter(display_name);
  parser.HandleNextDocument(counter);
}

}  // namespace hexapod::io
