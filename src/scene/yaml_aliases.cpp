#include "yaml_aliases.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/parser.h>

#include <sstream>
#include <vector>

namespace glint {

namespace {

// Sizes, in nodes with every alias expanded, of each open collection and of each anchored node.
// The sizes stay below written nodes + k_max_alias_nodes, because the count stops there.
class AliasCounter final : public YAML::EventHandler {
  public:
    explicit AliasCounter(const std::string& file) : m_file(file) {}

    void OnDocumentStart(const YAML::Mark&) override {}
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t anchor) override { add(1, anchor); }
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                  const std::string&) override {
        add(1, anchor);
    }
    void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        const std::uint64_t size = anchor < m_anchor_sizes.size() ? m_anchor_sizes[anchor] : 1;
        m_added += size;
        if (m_added > k_max_alias_nodes)
            throw Error(ErrorKind::scene, SourceLoc{m_file, mark.line + 1, mark.column + 1},
                        "alias: the file's aliases expand to more than " +
                            std::to_string(k_max_alias_nodes) +
                            " nodes (a limit, see the README's \"Limits\")");
        add(size, YAML::NullAnchor);
    }
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                         YAML::EmitterStyle::value) override {
        m_open.push_back({anchor, 1});
    }
    void OnSequenceEnd() override { close(); }
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                    YAML::EmitterStyle::value) override {
        m_open.push_back({anchor, 1});
    }
    void OnMapEnd() override { close(); }

  private:
    struct Open {
        YAML::anchor_t anchor;
        std::uint64_t size;
    };

    void add(std::uint64_t size, YAML::anchor_t anchor) {
        if (anchor != YAML::NullAnchor) {
            if (m_anchor_sizes.size() <= anchor) m_anchor_sizes.resize(anchor + 1, 1);
            m_anchor_sizes[anchor] = size;
        }
        if (!m_open.empty()) m_open.back().size += size;
    }
    void close() {
        if (m_open.empty()) return;
        const Open done = m_open.back();
        m_open.pop_back();
        add(done.size, done.anchor);
    }

    const std::string& m_file;
    std::vector<Open> m_open;
    std::vector<std::uint64_t> m_anchor_sizes; // by yaml-cpp's anchor id (1, 2, ...)
    std::uint64_t m_added = 0;
};

} // namespace

void check_alias_expansion(const std::string& text, const std::string& file_name) {
    // Without a '*' there is no alias; the common case costs one scan of the text.
    if (text.find('*') == std::string::npos) return;
    std::istringstream in(text);
    YAML::Parser parser(in);
    AliasCounter counter(file_name);
    try {
        parser.HandleNextDocument(counter); // YAML::Load, too, reads the first document only
    } catch (const YAML::Exception&) {
        // The loader's YAML::Load reports the syntax error with its position.
    }
}

} // namespace glint
