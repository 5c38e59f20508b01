#include "glint/plugin/params.h"

namespace glint {

const char* to_string(ParamType type) {
    switch (type) {
    case ParamType::number:
        return "number";
    case ParamType::integer:
        return "integer";
    case ParamType::boolean:
        return "boolean";
    case ParamType::color:
        return "color";
    case ParamType::vec3:
        return "vec3";
    case ParamType::string:
        return "string";
    case ParamType::transform:
        return "transform";
    case ParamType::color_map:
        return "color_map";
    case ParamType::warps:
        return "warps";
    }
    return "?";
}

} // namespace glint
