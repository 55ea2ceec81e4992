// Strip light paths (light.h) from OBJ line elements: readObjLinePath (obj_file.h).

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scene/detail/obj_data.h"
#include "engine/scene/detail/text.h"
#include "engine/scene/obj_file.h"

namespace illum {
namespace {

using detail::attribute;
using detail::ObjData;

// What tinyobj is given to read a path. rc10 keeps a group (`g`) only when it has faces
// (an object, `o`, also when it has lines), so `o` and `g` both become `o`, the name
// trimmed; `v` and `l` pass as written. Every other statement becomes an empty line, so
// that tinyobj's line numbers stay the file's: faces are not triangulated and no MTL is
// opened. Lines end as tinyobj ends them: at "\n", "\r\n" or "\r".
struct LineStatements {
    std::string text;
    std::vector<size_t> lineNumbers;  // of each `l`, in file order
    std::set<std::string> names;      // of every `o` and `g`
};

LineStatements lineStatements(std::string_view text) {
    LineStatements result;
    result.text.reserve(text.size());
    size_t lineNumber = 0;
    for (size_t start = 0; start < text.size();) {
        size_t end = std::min(text.find_first_of("\r\n", start), text.size());
        std::string_view line = text.substr(start, end - start);
        bool crlf = end + 1 < text.size() && text[end] == '\r' && text[end + 1] == '\n';
        start = end + (crlf ? 2 : 1);
        ++lineNumber;
        // A keyword, then a blank, then its arguments (tinyobj's IS_SPACE test).
        size_t first = std::min(line.find_first_not_of(" \t"), line.size());
        size_t keywordEnd = std::min(line.find_first_of(" \t", first), line.size());
        std::string_view keyword = line.substr(first, keywordEnd - first);
        if (keywordEnd < line.size() && (keyword == "v" || keyword == "l")) {
            result.text += line;
            if (keyword == "l") result.lineNumbers.push_back(lineNumber);
        } else if (keywordEnd < line.size() && (keyword == "o" || keyword == "g")) {
            std::string_view name = line.substr(keywordEnd);
            name.remove_prefix(std::min(name.find_first_not_of(" \t"), name.size()));
            name = name.substr(0, name.find_last_not_of(" \t") + 1);
            result.names.emplace(name);
            result.text += "o ";
            result.text += name;
        }
        result.text += '\n';
    }
    return result;
}

// One `l` of the path's object: its corners and the file line it is on.
struct LineElement {
    std::span<const tinyobj::index_t> corners;
    size_t lineNumber;
};

std::string objectLabel(const std::string& name) {
    return name.empty() ? "the lines before any o or g" : "object '" + name + "'";
}

// The objects with line elements, in file order, each once.
std::vector<std::string> namesWithLines(const std::vector<tinyobj::shape_t>& shapes) {
    std::vector<std::string> names;
    for (const tinyobj::shape_t& shape : shapes) {
        if (!shape.lines.num_line_vertices.empty() &&
            std::find(names.begin(), names.end(), shape.name) == names.end()) {
            names.push_back(shape.name);
        }
    }
    return names;
}

// The object whose line elements make the path: `objectName`, or the file's only one.
std::string pathObject(const std::vector<tinyobj::shape_t>& shapes,
                       const std::set<std::string>& namesInFile,
                       const std::optional<std::string>& objectName,
                       const ObjSource& objectSource) {
    std::vector<std::string> names = namesWithLines(shapes);
    std::vector<std::string> shown;
    for (const std::string& name : names)
        shown.push_back(name.empty() ? "(unnamed)" : name);
    const std::string known =
        names.empty() ? "the file has no line elements (l)"
                      : "objects with line elements (l): " + listWithLimit(shown, 20);
    if (objectName) {
        if (std::find(names.begin(), names.end(), *objectName) != names.end())
            return *objectName;
        if (namesInFile.count(*objectName)) {
            objectSource.fail("expected an object with line elements (l), but object '" +
                              *objectName + "' has none; " + known);
        }
        objectSource.fail(
            "expected the name of an object or group (o or g) in the file, got '" +
            *objectName + "'; " + known);
    }
    if (names.size() == 1) return names[0];
    if (names.empty())
        objectSource.fail(
            "expected line elements (l) for the strip's path; the file has none");
    objectSource.fail("expected \"object\" naming one of the file's " +
                      std::to_string(names.size()) + " " + known);
}

// The line elements of object `name`, in file order, each index checked.
std::vector<LineElement> lineElements(const ObjData& obj,
                                      const LineStatements& statements,
                                      const std::string& name, const ObjSource& source) {
    const size_t positionCount = obj.attrib.vertices.size() / 3;
    std::vector<LineElement> elements;
    size_t statement = 0;
    for (const tinyobj::shape_t& shape : obj.shapes) {
        std::span<const tinyobj::index_t> corners(shape.lines.indices);
        for (int count : shape.lines.num_line_vertices) {
            size_t line = statement < statements.lineNumbers.size()
                              ? statements.lineNumbers[statement]
                              : 0;
            ++statement;
            LineElement element{corners.first(size_t(count)), line};
            corners = corners.subspan(size_t(count));
            if (shape.name != name) continue;
            for (const tinyobj::index_t& corner : element.corners) {
                int index = corner.vertex_index;
                if (index >= 0 && size_t(index) < positionCount) continue;
                std::string target = index < 0 ? "a vertex before the first one"
                                               : "vertex " + std::to_string(index + 1);
                source.fail("the l on line " + std::to_string(line) + " refers to " +
                            target + " but the file has " +
                            std::to_string(positionCount) + " vertices");
            }
            elements.push_back(element);
        }
    }
    return elements;
}

// The vertex indices of the chained elements, a shared vertex once.
std::vector<int> chainedVertices(const std::vector<LineElement>& elements,
                                 const ObjData& obj, const std::string& name,
                                 const ObjSource& objectSource) {
    std::vector<int> chain;
    size_t previousLine = 0;
    for (const LineElement& element : elements) {
        if (element.corners.empty()) continue;
        size_t first = 0;
        if (!chain.empty()) {
            int start = element.corners[0].vertex_index, end = chain.back();
            if (start != end && attribute(obj.attrib.vertices, start) !=
                                    attribute(obj.attrib.vertices, end)) {
                objectSource.fail(
                    objectLabel(name) +
                    ": expected its line elements to form one chain, each starting where "
                    "the one before ends (l 1 2, l 2 3, ...), but the l on line " +
                    std::to_string(element.lineNumber) + " starts at vertex " +
                    std::to_string(start + 1) + " and the one before (line " +
                    std::to_string(previousLine) + ") ends at vertex " +
                    std::to_string(end + 1));
            }
            first = 1;
        }
        for (size_t i = first; i < element.corners.size(); ++i)
            chain.push_back(element.corners[i].vertex_index);
        previousLine = element.lineNumber;
    }
    return chain;
}

}  // namespace

std::vector<glm::dvec3> readObjLinePath(const ObjSource& source,
                                        const std::optional<std::string>& objectName,
                                        const std::string& objectKey) {
    const LineStatements statements = lineStatements(detail::readObjText(source).bytes());
    ObjData obj;
    detail::parseObjText(source, statements.text, nullptr, obj);
    const ObjSource objectSource{source.path, objectKey, source.fileName, source.files};
    const std::string name =
        pathObject(obj.shapes, statements.names, objectName, objectSource);
    std::vector<LineElement> elements = lineElements(obj, statements, name, source);
    std::vector<glm::dvec3> points;
    for (int index : chainedVertices(elements, obj, name, objectSource)) {
        Vec3 p = attribute(obj.attrib.vertices, index);
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            source.fail("a vertex position is not a finite number");
        points.push_back(glm::dvec3(p));
    }
    return points;
}

}  // namespace illum
