#include "yaml_to_ir.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <optional>
#include <sstream>
#include <vector>

namespace glint {

namespace {

// A copy of an anchored node for each alias: later stages (--set, say) change nodes in place,
// so two places must not share one. check_alias_expansion() has bounded the copies' total size.
ir::NodePtr deep_copy(const ir::Node& node) {
    auto copy = std::make_shared<ir::Node>(node);
    for (ir::NodePtr& item : copy->items) item = deep_copy(*item);
    for (ir::MapEntry& entry : copy->entries) entry.value = deep_copy(*entry.value);
    return copy;
}

// Builds the IR as yaml-cpp reports the document: each finished node goes into the innermost
// open map or list. In a map, nodes alternate between key and value.
class IrBuilder final : public YAML::EventHandler {
  public:
    IrBuilder(const std::string& file, FastLists& fast, Diagnostics& diagnostics,
              const StopToken* stop)
        : m_file(file), m_fast(fast), m_diagnostics(diagnostics), m_stop(stop) {}

    // The document's root: a null node at 1:1 for an empty document.
    ir::NodePtr root() {
        if (!m_root) {
            m_root = std::make_shared<ir::Node>();
            m_root->kind = ir::NodeKind::null;
        }
        if (m_root->kind == ir::NodeKind::null) m_root->loc = SourceLoc{m_file, 1, 1};
        return m_root;
    }
    // An error that makes the document unusable, thrown once the text has parsed (so a syntax
    // error anywhere is reported first, as yaml-cpp finds it).
    const std::optional<Error>& fatal() const { return m_fatal; }

    void OnDocumentStart(const YAML::Mark&) override {}
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        if (skipping()) return;
        finish(make(mark, ir::NodeKind::null), anchor);
    }
    void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  const std::string& value) override {
        if (skipping()) return;
        ir::NodePtr node = make(mark, ir::NodeKind::scalar);
        node->scalar = value;
        node->quoted = tag == "!"; // yaml-cpp tags quoted scalars with the non-specific "!"
        finish(std::move(node), anchor);
    }
    void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        if (skipping()) return;
        if (anchor < m_anchors.size() && m_anchors[anchor]) {
            finish(deep_copy(*m_anchors[anchor]), YAML::NullAnchor);
            return;
        }
        // `&a [*a]`: the anchor is still open, and its node would contain itself.
        ir::NodePtr node = make(mark, ir::NodeKind::null);
        if (!m_fatal && !suppressed_here())
            m_fatal = Error(ErrorKind::scene, node->loc,
                            "alias: refers to the map or list that contains it");
        finish(std::move(node), YAML::NullAnchor);
    }
    void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                         YAML::EmitterStyle::value) override {
        open(mark, ir::NodeKind::sequence, anchor);
    }
    void OnSequenceEnd() override { close(); }
    void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                    YAML::EmitterStyle::value) override {
        open(mark, ir::NodeKind::map, anchor);
    }
    void OnMapEnd() override { close(); }

  private:
    struct Open {
        ir::NodePtr node;
        YAML::anchor_t anchor;
        bool suppressed;         // inside a value or key that is not read: report nothing
        bool has_key = false;    // a map whose next node is the value of `key`
        bool skip_value = false; // that key was refused (not a name, or a duplicate)
        ir::NodePtr key;
    };

    ir::NodePtr make(const YAML::Mark& mark, ir::NodeKind kind) {
        // A stop is looked at every 4096 nodes: a few microseconds of parsing between looks.
        if ((++m_nodes & 4095) == 0 && m_stop) m_stop->check();
        auto node = std::make_shared<ir::Node>();
        node->kind = kind;
        // yaml-cpp counts from 0; editors and compilers count from 1.
        const auto [line, column] = m_fast.locate(mark.line + 1, mark.column + 1);
        node->loc = SourceLoc{m_file, line, column};
        return node;
    }

    // Whether a node starting now is not read: inside an unread value, or a map's key that is
    // itself a map or list (only its being one is reported).
    bool suppressed_here() const {
        if (m_open.empty()) return false;
        const Open& top = m_open.back();
        if (top.suppressed) return true;
        if (top.node->kind != ir::NodeKind::map) return false;
        return top.has_key ? top.skip_value : false;
    }
    bool suppressed_key() const {
        return !m_open.empty() && m_open.back().node->kind == ir::NodeKind::map &&
               !m_open.back().has_key;
    }

    // Events inside a map or list nested too deeply are dropped; it counts as one null node.
    bool skipping() const { return m_skip_depth > 0; }

    void open(const YAML::Mark& mark, ir::NodeKind kind, YAML::anchor_t anchor) {
        if (skipping()) {
            ++m_skip_depth;
            return;
        }
        ir::NodePtr node = make(mark, kind);
        const bool suppressed = suppressed_here() || suppressed_key();
        if (static_cast<int>(m_open.size()) > k_max_nesting) {
            if (!m_fatal && !suppressed)
                m_fatal = Error(ErrorKind::scene, node->loc,
                                "nesting: maps and lists nested deeper than " +
                                    std::to_string(k_max_nesting) +
                                    " levels (a limit, see the README's \"Limits\")");
            m_skip_depth = 1;
            return;
        }
        m_open.push_back(Open{std::move(node), anchor, suppressed, false, false, nullptr});
    }

    void close() {
        if (skipping()) {
            if (--m_skip_depth == 0) {
                auto null = std::make_shared<ir::Node>();
                null->kind = ir::NodeKind::null;
                finish(std::move(null), YAML::NullAnchor);
            }
            return;
        }
        if (m_open.empty()) return;
        Open done = std::move(m_open.back());
        m_open.pop_back();
        finish(std::move(done.node), done.anchor);
    }

    void finish(ir::NodePtr node, YAML::anchor_t anchor) {
        if (anchor != YAML::NullAnchor) {
            if (m_anchors.size() <= anchor) m_anchors.resize(anchor + 1);
            m_anchors[anchor] = node;
        }
        if (m_open.empty()) {
            m_root = std::move(node);
            return;
        }
        Open& top = m_open.back();
        if (top.node->kind == ir::NodeKind::sequence) {
            top.node->items.push_back(std::move(node));
            return;
        }
        if (!top.has_key) {
            top.has_key = true;
            top.skip_value = top.suppressed;
            if (!top.suppressed) {
                if (node->kind != ir::NodeKind::scalar) {
                    m_diagnostics.error(
                        node->loc,
                        "map key: must be a plain name (got a " +
                            std::string(node->kind == ir::NodeKind::map ? "map" : "list") + ")");
                    top.skip_value = true;
                } else if (const ir::MapEntry* earlier = top.node->find(node->scalar)) {
                    m_diagnostics.error(node->loc, "key \"" + node->scalar +
                                                       "\": duplicate (first written at " +
                                                       earlier->key_loc.to_string() + ")");
                    top.skip_value = true;
                }
            }
            top.key = std::move(node);
            return;
        }
        top.has_key = false;
        const ir::NodePtr key = std::move(top.key);
        if (top.skip_value) return;
        // An empty value (`fov:` and a line break) has yaml-cpp's mark of whatever comes next:
        // the next line, or the end of the file (reported at its last line's column 1). Its
        // errors point just after its key.
        if (node->kind == ir::NodeKind::null &&
            (node->loc.line != key->loc.line || node->loc.column <= key->loc.column))
            node->loc = SourceLoc{m_file, key->loc.line,
                                  key->loc.column + static_cast<int>(key->scalar.size()) + 1};
        ir::MapEntry entry;
        entry.key_loc = key->loc;
        entry.key = key->scalar;
        entry.value = std::move(node);
        // A fast list (fast_lists.h) cut from the text: its numbers belong here.
        if (!m_fast.at.empty() && entry.value->kind == ir::NodeKind::sequence &&
            entry.value->items.empty() && fast_list_form(entry.key) != FastListForm::none) {
            const SourceLoc at = entry.value->loc;
            auto it = m_fast.at.find({at.line, at.column});
            if (it != m_fast.at.end()) {
                entry.value->scalar = std::move(it->second); // fast_lists.h: packed
                ++m_fast.used;
            }
        }
        top.node->entries.push_back(std::move(entry));
    }

    const std::string& m_file;
    FastLists& m_fast;
    Diagnostics& m_diagnostics;
    const StopToken* m_stop;
    std::vector<Open> m_open;
    std::vector<ir::NodePtr> m_anchors; // by yaml-cpp's anchor id (1, 2, ...), once finished
    ir::NodePtr m_root;
    std::optional<Error> m_fatal;
    int m_skip_depth = 0;
    unsigned m_nodes = 0;
};

} // namespace

ir::NodePtr yaml_to_ir(const std::string& text, const std::string& file, FastLists& fast,
                       Diagnostics& diagnostics, const StopToken* stop) {
    std::istringstream in(text);
    YAML::Parser parser(in);
    IrBuilder builder(file, fast, diagnostics, stop);
    parser.HandleNextDocument(builder); // YAML::Load, too, reads the first document only
    if (builder.fatal()) throw *builder.fatal();
    return builder.root();
}

} // namespace glint
