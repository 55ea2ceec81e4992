// glTF accessors, checked against their buffer views, and the mesh primitives read
// from them (detail/gltf_reader.h).

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "engine/scene/detail/gltf_reader.h"
#include "engine/scene/detail/text.h"
#include "engine/scene/gltf_mapping.h"
#include "engine/scene/settings.h"

namespace illum::detail {

namespace {

size_t componentSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return 4;
        default:
            return 0;
    }
}

size_t componentCount(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return 1;
        case TINYGLTF_TYPE_VEC2:
            return 2;
        case TINYGLTF_TYPE_VEC3:
            return 3;
        case TINYGLTF_TYPE_VEC4:
            return 4;
        default:
            return 0;
    }
}

}  // namespace

GltfReader::AccessorView GltfReader::accessor(
    int a, const std::string& use, std::initializer_list<int> types,
    std::initializer_list<int> componentTypes) const {
    if (a < 0 || size_t(a) >= model_.accessors.size()) {
        fail(use, "expected an index into accessors (" +
                      std::to_string(model_.accessors.size()) + " of them), got " +
                      std::to_string(a));
    }
    const tinygltf::Accessor& accessor = model_.accessors[size_t(a)];
    const std::string key = index("accessors", size_t(a));
    if (std::find(types.begin(), types.end(), accessor.type) == types.end())
        fail(key + ".type", "not the element type " + use + " needs");
    if (std::find(componentTypes.begin(), componentTypes.end(), accessor.componentType) ==
        componentTypes.end()) {
        fail(key + ".componentType", "not a component type " + use +
                                         " can have here (got " +
                                         std::to_string(accessor.componentType) + ")");
    }
    if (accessor.sparse.isSparse) fail(key + ".sparse", "sparse accessors are not read");
    AccessorView view;
    view.count = accessor.count;
    view.componentType = accessor.componentType;
    const size_t element =
        componentSize(accessor.componentType) * componentCount(accessor.type);
    view.stride = element;
    if (accessor.bufferView < 0) {  // all zeros, as glTF says, but not without end
        if (view.count > kMaxZeroElements) {
            fail(key + ".count", std::to_string(view.count) +
                                     " elements without a bufferView; at most " +
                                     std::to_string(kMaxZeroElements) + " are read");
        }
        return view;
    }
    if (size_t(accessor.bufferView) >= model_.bufferViews.size()) {
        fail(key + ".bufferView", "expected an index into bufferViews (" +
                                      std::to_string(model_.bufferViews.size()) +
                                      " of them), got " +
                                      std::to_string(accessor.bufferView));
    }
    const tinygltf::BufferView& bufferView =
        model_.bufferViews[size_t(accessor.bufferView)];
    if (bufferView.byteStride != 0) {
        if (bufferView.byteStride < element) {
            fail(index("bufferViews", size_t(accessor.bufferView)) + ".byteStride",
                 "smaller than the elements of " + key);
        }
        view.stride = bufferView.byteStride;
    }
    // The last element must end inside the view: offset + stride (count - 1) + element.
    if (view.count > 0) {
        const size_t length = bufferView.byteLength;
        bool fits =
            accessor.byteOffset <= length && element <= length - accessor.byteOffset;
        if (fits) {
            size_t room = length - accessor.byteOffset - element;
            fits = view.count - 1 <= room / view.stride;
        }
        if (!fits) {
            fail(key, std::to_string(view.count) + " elements from byte " +
                          std::to_string(accessor.byteOffset) +
                          " do not fit in bufferViews[" +
                          std::to_string(accessor.bufferView) + "] (" +
                          std::to_string(length) + " bytes)");
        }
    }
    if (accessor.byteOffset % componentSize(accessor.componentType) != 0 ||
        bufferView.byteOffset % componentSize(accessor.componentType) != 0) {
        fail(key + ".byteOffset", "not aligned to its components");
    }
    const tinygltf::Buffer& buffer = model_.buffers[size_t(bufferView.buffer)];
    view.data = buffer.data.data() + bufferView.byteOffset + accessor.byteOffset;
    return view;
}

namespace {

// One component: a float, or with KHR_mesh_quantization an integer, normalized (to
// [-1, 1] or [0, 1], as glTF says) when the accessor says so.
float readComponent(const unsigned char* p, int componentType, bool normalized) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            int8_t v;
            std::memcpy(&v, p, 1);
            return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return normalized ? float(*p) / 255.0f : float(*p);
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            int16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            uint16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? float(v) / 65535.0f : float(v);
        }
        default: {
            float v;
            std::memcpy(&v, p, 4);
            return v;
        }
    }
}

}  // namespace

std::vector<Vec3> GltfReader::readVec3(int a, const std::string& use) const {
    const bool quantized = quantized_;
    AccessorView view =
        quantized
            ? accessor(
                  a, use, {TINYGLTF_TYPE_VEC3},
                  {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
                   TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT,
                   TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT})
            : accessor(a, use, {TINYGLTF_TYPE_VEC3}, {TINYGLTF_COMPONENT_TYPE_FLOAT});
    std::vector<Vec3> values(view.count, Vec3(0.0f));
    if (!view.data) return values;
    const bool normalized = model_.accessors[size_t(a)].normalized;
    const size_t size = componentSize(view.componentType);
    for (size_t i = 0; i < view.count; ++i) {
        const unsigned char* element = view.data + i * view.stride;
        Vec3 v(readComponent(element, view.componentType, normalized),
               readComponent(element + size, view.componentType, normalized),
               readComponent(element + 2 * size, view.componentType, normalized));
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
            fail(index("accessors", size_t(a)),
                 "element " + std::to_string(i) + " is not finite (" + use + ")");
        }
        values[i] = v;
    }
    return values;
}

std::vector<Vec2> GltfReader::readUvs(int a, const std::string& use) const {
    AccessorView view =
        accessor(a, use, {TINYGLTF_TYPE_VEC2},
                 {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
                  TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT,
                  TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT});
    std::vector<Vec2> values(view.count, Vec2(0.0f, 1.0f));
    if (!view.data) return values;
    const bool normalized = model_.accessors[size_t(a)].normalized;
    const size_t size = componentSize(view.componentType);
    for (size_t i = 0; i < view.count; ++i) {
        const unsigned char* element = view.data + i * view.stride;
        Vec2 uv(readComponent(element, view.componentType, normalized),
                readComponent(element + size, view.componentType, normalized));
        if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) {
            fail(index("accessors", size_t(a)),
                 "element " + std::to_string(i) + " is not finite (" + use + ")");
        }
        values[i] = Vec2(uv.x, 1.0f - uv.y);
    }
    return values;
}

bool GltfReader::wantsUvs(int material) const {
    if (uvsForAll_) return true;
    if (material < 0 || size_t(material) >= model_.materials.size()) return false;
    const tinygltf::Material& m = model_.materials[size_t(material)];
    const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
    if (IllumExtras extras(m.extras_json_string, "", path_); extras.present())
        return extras.find("textures").has_value();
    return pbr.baseColorTexture.index >= 0 || pbr.metallicRoughnessTexture.index >= 0 ||
           m.normalTexture.index >= 0 || m.occlusionTexture.index >= 0 ||
           m.emissiveTexture.index >= 0 ||
           (m.extensions.count("KHR_materials_transmission") &&
            m.extensions.at("KHR_materials_transmission").Has("transmissionTexture"));
}

std::vector<uint32_t> GltfReader::readIndices(int a, const std::string& use) const {
    AccessorView view = accessor(
        a, use, {TINYGLTF_TYPE_SCALAR},
        {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
         TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT});
    std::vector<uint32_t> values(view.count, 0);
    if (!view.data) return values;
    for (size_t i = 0; i < view.count; ++i) {
        const unsigned char* p = view.data + i * view.stride;
        if (view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
            values[i] = *p;
        } else if (view.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
            uint16_t v;
            std::memcpy(&v, p, 2);
            values[i] = v;
        } else {
            std::memcpy(&values[i], p, 4);
        }
    }
    return values;
}

namespace {

const char* modeName(int mode) {
    switch (mode) {
        case TINYGLTF_MODE_POINTS:
            return "points";
        case TINYGLTF_MODE_LINE:
            return "lines";
        case TINYGLTF_MODE_LINE_LOOP:
            return "line loops";
        case TINYGLTF_MODE_LINE_STRIP:
            return "line strips";
        default:
            return "an unknown mode";
    }
}

}  // namespace

const std::vector<MeshPart>& GltfReader::meshParts(size_t m) {
    auto found = parts_.find(m);
    if (found != parts_.end()) return found->second;
    std::vector<MeshPart> parts;
    // (POSITION, NORMAL, the TEXCOORDs read) -> its part
    std::map<std::vector<int>, size_t> firstParts;
    const tinygltf::Mesh& mesh = model_.meshes[m];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
        const tinygltf::Primitive& primitive = mesh.primitives[p];
        const std::string key =
            index("meshes", m) + ".primitives[" + std::to_string(p) + "]";
        int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            warn(key + ": " + modeName(mode) + " are not drawn");
            continue;
        }
        auto position = primitive.attributes.find("POSITION");
        if (position == primitive.attributes.end())
            fail(key + ".attributes", "a triangle primitive needs POSITION");
        MeshPart part;
        auto normal = primitive.attributes.find("NORMAL");
        std::vector<int> accessors{
            position->second, normal != primitive.attributes.end() ? normal->second : -1};
        std::vector<int> uvAccessors;
        if (wantsUvs(primitive.material)) {
            for (int k = 0;; ++k) {
                auto uv = primitive.attributes.find("TEXCOORD_" + std::to_string(k));
                if (uv == primitive.attributes.end()) break;
                uvAccessors.push_back(uv->second);
            }
        }
        accessors.insert(accessors.end(), uvAccessors.begin(), uvAccessors.end());
        auto first = firstParts.find(accessors);
        if (first != firstParts.end()) part.sharedWith = int(first->second);
        if (part.sharedWith < 0)
            part.positions = readVec3(position->second, key + ".attributes.POSITION");
        const size_t vertices = part.sharedWith >= 0
                                    ? parts[size_t(part.sharedWith)].positions.size()
                                    : part.positions.size();
        if (part.sharedWith < 0 && normal != primitive.attributes.end()) {
            part.normals = readVec3(normal->second, key + ".attributes.NORMAL");
            if (part.normals.size() != vertices) {
                fail(index("accessors", size_t(normal->second)) + ".count",
                     "NORMAL has " + std::to_string(part.normals.size()) +
                         " elements, POSITION " + std::to_string(vertices));
            }
            bool usable = std::all_of(part.normals.begin(), part.normals.end(),
                                      [](Vec3 n) { return glm::length(n) > 1e-12f; });
            if (!usable) {
                warn(key + ".attributes.NORMAL: zero normals; computed instead");
                part.normals.clear();
            }
            for (Vec3& n : part.normals) n = glm::normalize(n);
        }
        for (size_t k = 0; part.sharedWith < 0 && k < uvAccessors.size(); ++k) {
            const std::string use = key + ".attributes.TEXCOORD_" + std::to_string(k);
            part.uvSets.push_back(readUvs(uvAccessors[k], use));
            if (part.uvSets.back().size() != vertices) {
                fail(index("accessors", size_t(uvAccessors[k])) + ".count",
                     "TEXCOORD_" + std::to_string(k) + " has " +
                         std::to_string(part.uvSets.back().size()) +
                         " elements, POSITION " + std::to_string(vertices));
            }
        }
        std::vector<uint32_t> corners;
        if (primitive.indices >= 0) {
            corners = readIndices(primitive.indices, key + ".indices");
            for (size_t i = 0; i < corners.size(); ++i) {
                if (corners[i] >= vertices) {
                    fail(index("accessors", size_t(primitive.indices)),
                         "index " + std::to_string(i) + " is " +
                             std::to_string(corners[i]) + ", past the " +
                             std::to_string(vertices) + " vertices of " + key);
                }
            }
        } else {
            if (vertices > std::numeric_limits<uint32_t>::max())
                fail(key, "too many vertices");
            corners.resize(vertices);
            for (size_t i = 0; i < vertices; ++i) corners[i] = uint32_t(i);
        }
        auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
            if (a != b && b != c && a != c) part.triangles.push_back({a, b, c});
        };
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            for (size_t i = 0; i + 2 < corners.size(); i += 3)
                add(corners[i], corners[i + 1], corners[i + 2]);
        } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            for (size_t i = 0; i + 2 < corners.size(); ++i) {
                if (i % 2 == 0) {
                    add(corners[i], corners[i + 1], corners[i + 2]);
                } else {
                    add(corners[i + 1], corners[i], corners[i + 2]);
                }
            }
        } else {
            for (size_t i = 1; i + 1 < corners.size(); ++i)
                add(corners[0], corners[i], corners[i + 1]);
        }
        if (part.triangles.size() > kMaxGltfTriangles) {
            fail(key, std::to_string(part.triangles.size()) +
                          " triangles; a scene holds at most " +
                          std::to_string(kMaxGltfTriangles));
        }
        if (primitive.material >= 0 &&
            size_t(primitive.material) >= model_.materials.size()) {
            fail(key + ".material", "expected an index into materials (" +
                                        std::to_string(model_.materials.size()) +
                                        " of them), got " +
                                        std::to_string(primitive.material));
        }
        part.material = primitive.material;
        if (part.sharedWith < 0 && !part.normals.empty())
            firstParts.emplace(accessors, parts.size());
        if (part.sharedWith < 0 && part.normals.empty()) {
            // glTF: without normals, flat ones. Each triangle gets its own corners.
            MeshPart flat;
            flat.material = part.material;
            flat.uvSets.resize(part.uvSets.size());
            for (const glm::uvec3& t : part.triangles) {
                uint32_t base = uint32_t(flat.positions.size());
                for (int corner = 0; corner < 3; ++corner) {
                    flat.positions.push_back(part.positions[t[corner]]);
                    for (size_t k = 0; k < part.uvSets.size(); ++k)
                        flat.uvSets[k].push_back(part.uvSets[k][t[corner]]);
                }
                flat.triangles.push_back({base, base + 1, base + 2});
            }
            part = std::move(flat);
        }
        parts.push_back(std::move(part));
    }
    return parts_.emplace(m, std::move(parts)).first->second;
}

}  // namespace illum::detail
