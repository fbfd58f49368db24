#include "analysis/design/yaml_lint.hpp"

#include <yaml-cpp/yaml.h>
#include <yaml-cpp/eventhandler.h>

#include <map>
#include <sstream>
#include <vector>

#include "core/input_error.hpp"

namespace blue::design {
namespace {

// Walks the parser's events with one frame per open map or sequence. In a map, scalar events
// alternate key, value; a key that is already in the frame's set is a duplicate.
class DuplicateKeyFinder : public YAML::EventHandler {
 public:
  /// Thrown when the parser reports more than `max_events` events (see refuse_duplicate_keys).
  struct TooManyEvents {};
  DuplicateKeyFinder(std::string file, std::size_t max_events) : file_(std::move(file)), max_events_(max_events) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { value_or_key("", mark, false); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { value_or_key("", mark, false); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string& value) override {
    value_or_key(value, mark, true);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(false, mark);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(true, mark);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    bool is_map = false;
    bool expect_key = true;
    std::string path;
    std::string current_key;       // the key whose value is being read (maps)
    std::size_t index = 0;         // next element index (sequences)
    std::map<std::string, int> keys;  // key -> 1-based line
  };

  std::string child_path(const Frame& f) const {
    if (f.is_map) return f.path.empty() ? f.current_key : f.path + "." + f.current_key;
    return f.path + "[" + std::to_string(f.index) + "]";
  }

  // A scalar (or null/alias) event: a key or a value of the innermost frame.
  void value_or_key(const std::string& text, const YAML::Mark& mark, bool scalar) {
    count();
    if (stack_.empty()) return;
    Frame& f = stack_.back();
    if (!f.is_map) {
      ++f.index;
      return;
    }
    if (f.expect_key) {
      if (scalar) {
        const int line = mark.line + 1;
        const auto [it, inserted] = f.keys.emplace(text, line);
        if (!inserted) {
          std::ostringstream m;
          m << file_ << ':' << line << ": " << (f.path.empty() ? std::string() : f.path + ": ") << "key '" << text
            << "' appears twice in one map (first at line " << it->second
            << "); a value is stated once: remove one of them";
          throw InputError(m.str());
        }
        f.current_key = text;
      }
      f.expect_key = false;
    } else {
      f.expect_key = true;
    }
  }

  void count() {
    if (++events_ > max_events_) throw TooManyEvents{};
  }
  void open(bool is_map, const YAML::Mark& mark) {
    count();
    if (stack_.size() >= static_cast<std::size_t>(kMaxYamlDepth))
      throw InputError(file_ + (mark.line >= 0 ? ":" + std::to_string(mark.line + 1) : std::string()) +
                       ": maps and lists nested more than " + std::to_string(kMaxYamlDepth) +
                       " levels deep, the limit for a design file");
    Frame child;
    child.is_map = is_map;
    if (!stack_.empty()) child.path = child_path(stack_.back());
    stack_.push_back(std::move(child));
  }

  // A closed container is the value (or, for complex keys, the key) of its parent.
  void close() {
    stack_.pop_back();
    if (stack_.empty()) return;
    Frame& f = stack_.back();
    if (f.is_map) f.expect_key = !f.expect_key;
    else ++f.index;
  }

  std::string file_;
  std::size_t max_events_ = 0, events_ = 0;
  std::vector<Frame> stack_;
};

}  // namespace

void refuse_duplicate_keys(const std::string& text, const std::string& file_name) {
  std::istringstream in(text);
  DuplicateKeyFinder finder(file_name, 16 * text.size() + 64);
  try {
    // The first document only: YAML::Load reads no other (and yaml-cpp's parser can report
    // an endless run of one-event documents for some malformed input: found by fuzz_design).
    YAML::Parser parser(in);
    parser.HandleNextDocument(finder);
  } catch (const YAML::Exception&) {
    // Not valid YAML: YAML::Load reports it with the parser's own message and line.
  } catch (const DuplicateKeyFinder::TooManyEvents&) {
    // More events than the text can hold: a parser loop, not a design; YAML::Load decides.
  }
}

namespace {

// Counts the nodes of one document and remembers where it starts.
class DocumentProbe : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { start = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { ++nodes; }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override { ++nodes; }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    ++nodes;
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    ++nodes;
  }
  void OnMapEnd() override {}
  YAML::Mark start = YAML::Mark::null_mark();
  std::size_t nodes = 0;
};

std::string at_line(const std::string& file_name, const YAML::Mark& m) {
  return file_name + (m.line >= 0 ? ":" + std::to_string(m.line + 1) : std::string());
}

}  // namespace

void refuse_extra_documents(const std::string& text, const std::string& file_name) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentProbe first, second;
  try {
    if (!parser.HandleNextDocument(first)) return;
    if (!parser.HandleNextDocument(second)) return;
  } catch (const YAML::Exception& e) {
    // The first document loaded, so the error is in what follows it: a second document.
    throw InputError(at_line(file_name, e.mark) + ": text after the first YAML document is not valid YAML (" + e.msg +
                     "); a design file is one document: remove everything after it");
  }
  // A lone "---" or "..." at the end opens an empty document: harmless, accepted.
  if (second.nodes == 0) return;
  throw InputError(at_line(file_name, second.start) +
                   ": a second YAML document starts here; a design file is one document (blue reads only the "
                   "first, so everything from here on would be ignored): merge it into the first or remove it");
}

}  // namespace blue::design
