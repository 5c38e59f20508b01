#include "glint/plugin/params.h"

#include "glint/core/error.h"

namespace glint {

const char* to_string(ParamType type) {
    switch (type) {
    case ParamType::number: return "number";
    case ParamType::integer: return "integer";
    case ParamType::boolean: return "boolean";
    case ParamType::color: return "color";
    case ParamType::vec3: return "vec3";
    case ParamType::string: return "string";
    }
    return "?";
}

const ParamValue& ParamValues::at(const std::string& name) const {
    auto it = m_values.find(name);
    // A plugin asking for a parameter it did not declare is a programming error in the plugin.
    if (it == m_values.end())
        throw Error(ErrorKind::render, "plugin asked for undeclared parameter \"" + name + "\"");
    return it->second;
}

} // namespace glint
