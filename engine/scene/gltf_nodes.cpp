// What a glTF file's nodes place: its meshes, lights and cameras (detail/gltf_reader.h).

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
#include "engine/scene/obj_file.h"
#include "engine/scene/settings.h"

namespace illum::detail {

namespace {

// The parts' TEXCOORD sets, concatenated as their positions are, when a triangle's
// material is textured; a part without set k reads (0, 0) there. False when a material
// is textured but no part has a set.
bool addUvSets(const std::vector<MeshPart>& parts, TriangleMesh& mesh,
               const Scene& scene) {
    bool textured =
        std::any_of(mesh.materialIds.begin(), mesh.materialIds.end(),
                    [&](uint32_t id) { return scene.materials[id].textured(); });
    size_t sets = 0;
    for (const MeshPart& part : parts) sets = std::max(sets, part.uvSets.size());
    if (!textured) return true;
    if (sets == 0) return false;
    mesh.uvSets.assign(sets, {});
    for (std::vector<Vec2>& set : mesh.uvSets) set.reserve(mesh.positions.size());
    for (const MeshPart& part : parts) {
        if (part.sharedWith >= 0) continue;
        for (size_t k = 0; k < sets; ++k) {
            std::vector<Vec2>& set = mesh.uvSets[k];
            if (k < part.uvSets.size()) {
                set.insert(set.end(), part.uvSets[k].begin(), part.uvSets[k].end());
            } else {
                set.resize(set.size() + part.positions.size(), Vec2(0.0f));
            }
        }
    }
    return true;
}

}  // namespace

void GltfReader::addMeshes(const std::vector<NodeInstance>& instances,
                           const glm::dmat4& sceneFromFile,
                           std::optional<uint32_t> overrideMaterial,
                           const std::optional<std::string>& meshName,
                           std::optional<bool> thin, Scene& scene) {
    uint64_t triangles = 0;
    std::vector<std::string> closedThin;  // the meshes closedThinGlass() finds
    bool warnedNoUvs = false;
    uvsForAll_ = overrideMaterial && *overrideMaterial < scene.materials.size() &&
                 scene.materials[*overrideMaterial].textured();
    for (const NodeInstance& instance : instances) {
        const tinygltf::Node& node = model_.nodes[instance.node];
        if (node.mesh < 0) continue;
        const std::vector<MeshPart>& parts = meshParts(size_t(node.mesh));
        TriangleMesh mesh;
        const std::string& glTFName = model_.meshes[size_t(node.mesh)].name;
        mesh.name =
            meshName.value_or(fileName_ + ":" +
                              (!node.name.empty()  ? node.name
                               : !glTFName.empty() ? glTFName
                                                   : index("nodes", instance.node)));
        mesh.thin = thin;
        IllumExtras extras(node.extras_json_string, index("nodes", instance.node), path_);
        if (auto v = extras.find("thin"); v && !thin) mesh.thin = detail::readBool(*v);
        if (auto v = extras.find("lightSurface");
            v && detail::readBool(*v) && lightSurfacesAreLights_)
            continue;  // the light it shows is one of extras.illum.lights
        bool computeNormals = false;
        std::vector<uint32_t> bases(parts.size(), 0);  // each part's first vertex
        for (size_t p = 0; p < parts.size(); ++p) {
            const MeshPart& part = parts[p];
            triangles += part.triangles.size();
            if (triangles + scene.triangleCount() > kMaxGltfTriangles) {
                fail(index("nodes", instance.node) + ".mesh",
                     "the scene would have more than " +
                         std::to_string(kMaxGltfTriangles) + " triangles");
            }
            uint32_t id =
                overrideMaterial ? *overrideMaterial : materialId(part.material, scene);
            if (part.sharedWith >= 0) {
                bases[p] = bases[size_t(part.sharedWith)];
            } else {
                bases[p] = uint32_t(mesh.positions.size());
                mesh.positions.insert(mesh.positions.end(), part.positions.begin(),
                                      part.positions.end());
                if (part.normals.empty()) {
                    computeNormals = true;
                    mesh.normals.resize(mesh.positions.size(), Vec3(0, 0, 1));
                } else {
                    mesh.normals.insert(mesh.normals.end(), part.normals.begin(),
                                        part.normals.end());
                }
            }
            const uint32_t base = bases[p];
            // A MASK whose one alpha is below its cutoff is nowhere: its triangles are
            // left out (their vertices stay, for the parts that share them).
            if (!overrideMaterial && maskedOut(part.material)) continue;
            for (const glm::uvec3& t : part.triangles) {
                mesh.triangles.push_back(t + glm::uvec3(base));
                mesh.materialIds.push_back(id);
            }
        }
        if (mesh.triangles.empty()) continue;
        if (!addUvSets(parts, mesh, scene) && !warnedNoUvs) {
            warnedNoUvs = true;
            warn(index("nodes", instance.node) +
                 ": its mesh has a textured material but no TEXCOORD; its textures read "
                 "(0, 0)");
        }
        if (!transformMesh(mesh, sceneFromFile * instance.worldFromNode)) {
            fail(index("nodes", instance.node),
                 "a transformed vertex position does not fit in a float (about 3.4e38), "
                 "measured from the camera eye");
        }
        if (computeNormals) {
            // Flat parts have their own corners: their computed normals are the faces'.
            std::vector<Vec3> given = mesh.normals;
            computeVertexNormals(mesh);
            size_t v = 0;
            for (const MeshPart& part : parts) {
                if (!part.normals.empty()) {
                    std::copy(given.begin() + long(v),
                              given.begin() + long(v + part.positions.size()),
                              mesh.normals.begin() + long(v));
                }
                v += part.positions.size();
            }
        }
        if (closedThinGlass(mesh)) closedThin.push_back(index("nodes", instance.node));
        scene.meshes.push_back(std::move(mesh));
    }
    if (!closedThin.empty()) {
        warn(
            listWithLimit(closedThin, 3) +
            ": closed, with KHR_materials_transmission but no KHR_materials_volume, so a "
            "thin sheet as glTF says (it bends nothing); " +
            closedOption_ +
            " reads closed meshes as media of their ior, as Cycles renders Blender's "
            "glass");
    }
}

void GltfReader::addLights(const std::vector<NodeInstance>& instances,
                           const glm::dmat4& sceneFromFile, Scene& scene) const {
    for (const NodeInstance& instance : instances) {
        const tinygltf::Node& node = model_.nodes[instance.node];
        auto extension = node.extensions.find("KHR_lights_punctual");
        if (extension == node.extensions.end()) continue;
        size_t l = size_t(extension->second.Get("light").Get<int>());  // checked
        const tinygltf::Light& light = model_.lights[l];
        const std::string key =
            "extensions.KHR_lights_punctual.lights[" + std::to_string(l) + "]";
        if (!(std::isfinite(light.intensity) && light.intensity >= 0.0))
            fail(key + ".intensity", "expected a finite number >= 0");
        Color color = colorOf(light.color, Color(1.0f));
        if (!(glm::all(glm::greaterThanEqual(color, Color(0.0f))) &&
              glm::all(glm::lessThan(color, Color(1e30f))))) {
            fail(key + ".color", "expected three finite numbers >= 0");
        }
        // Candela or lux to I_i (gltf_mapping.h): the same factor for every kind.
        Color intensity = color * float(intensityFromPhotometric(light.intensity));
        IllumExtras extras(light.extras_json_string, key, path_);
        std::optional<bool> castShadows;
        if (auto v = extras.find("castShadows")) castShadows = detail::readBool(*v);
        auto attenuation = [&](std::optional<double> range) {
            if (auto v = extras.find("attenuation")) return detail::readAttenuation(*v);
            return attenuationForRange(range);
        };
        glm::dmat4 sceneFromNode = sceneFromFile * instance.worldFromNode;
        glm::dvec3 position(sceneFromNode * glm::dvec4(0.0, 0.0, 0.0, 1.0));
        glm::dvec3 axis = glm::dmat3(sceneFromNode) * glm::dvec3(0.0, 0.0, -1.0);
        double axisLength = glm::length(axis);
        if (!(axisLength > 0.0) || !std::isfinite(axisLength))
            fail(index("nodes", instance.node), "the light's node transform is singular");
        Vec3 direction(axis / axisLength);
        std::optional<double> range;
        if (light.range > 0.0 && std::isfinite(light.range))
            range = light.range;  // not scaled by the node, as KHR_lights_punctual says
        if (light.type == "directional") {
            scene.lights.push_back(DirectionalLight{intensity, direction, castShadows});
        } else if (light.type == "point") {
            scene.lights.push_back(
                PointLight{intensity, Vec3(position), attenuation(range), castShadows});
        } else if (light.type == "spot") {
            double inner = light.spot.innerConeAngle, outer = light.spot.outerConeAngle;
            constexpr double kHalfPi = 1.57079632679489661923;
            if (!(outer > 0.0 && outer <= kHalfPi))
                fail(key + ".spot.outerConeAngle", "expected an angle in (0, pi/2]");
            // The spec asks inner < outer; Blender writes a spot of blend 0 as inner ==
            // outer, a hard edge, which the spec's falloff formula handles.
            if (!(inner >= 0.0 && inner <= outer))
                fail(key + ".spot.innerConeAngle",
                     "expected an angle in [0, outerConeAngle]");
            SpotConeFit fit = fitSpotCone(inner, outer);
            SpotLight spot;
            spot.intensity = intensity;
            spot.position = Vec3(position);
            spot.axis = direction;
            spot.cosCutoff = fit.cosCutoff;
            spot.angularExponent = fit.angularExponent;
            spot.attenuation = attenuation(range);
            spot.castShadows = castShadows;
            if (auto v = extras.find("cutoff")) {
                constexpr double kDegrees = 3.14159265358979323846 / 180.0;
                spot.cosCutoff = float(std::cos(
                    detail::readNumber(*v, detail::Interval{0.0, 180.0}) * kDegrees));
            }
            if (auto v = extras.find("exponent"))
                spot.angularExponent = detail::readNumber(*v, detail::kNonNegative);
            scene.lights.push_back(spot);
        } else {
            fail(key + ".type",
                 "expected point, spot or directional, got '" + light.type + "'");
        }
    }
}

std::optional<std::pair<size_t, glm::dmat4>> GltfReader::camera(
    const std::vector<NodeInstance>& instances, const std::string& selector) const {
    // Each camera with the first node that places it.
    std::map<size_t, glm::dmat4> placed;
    for (const NodeInstance& instance : instances) {
        int c = model_.nodes[instance.node].camera;
        if (c >= 0) placed.emplace(size_t(c), instance.worldFromNode);
    }
    std::vector<std::string> usable;
    for (const auto& [c, transform] : placed) {
        const tinygltf::Camera& camera = model_.cameras[c];
        if (camera.type != "perspective") continue;
        usable.push_back(std::to_string(c) +
                         (camera.name.empty() ? "" : " '" + camera.name + "'"));
    }
    for (const auto& [c, transform] : placed) {
        if (model_.cameras[c].type != "perspective")
            warn(index("cameras", c) + " is not a perspective camera; it is not used");
    }
    auto isChosen = [&](size_t c) {
        if (selector.empty()) return true;
        if (model_.cameras[c].name == selector) return true;
        auto digit = [](char ch) { return ch >= '0' && ch <= '9'; };
        return std::all_of(selector.begin(), selector.end(), digit) &&
               selector.size() < 10 && std::stoul(selector) == c;
    };
    for (const auto& [c, transform] : placed) {
        if (model_.cameras[c].type == "perspective" && isChosen(c))
            return std::pair{c, transform};
    }
    if (!selector.empty()) {
        throw SceneError(
            path_, "cameras",
            "no perspective camera in the scene is named or numbered '" + selector +
                "'; the scene's: " +
                (usable.empty() ? std::string("none") : listWithLimit(usable, 20)));
    }
    return std::nullopt;
}

CameraSettings GltfReader::cameraSettings(size_t c, const glm::dmat4& worldFromNode,
                                          glm::dvec3& eye) const {
    const tinygltf::PerspectiveCamera& perspective = model_.cameras[c].perspective;
    const std::string key = index("cameras", c) + ".perspective";
    constexpr double kPi = 3.14159265358979323846;
    if (!(perspective.yfov > 0.0 && perspective.yfov < kPi))
        fail(key + ".yfov", "expected an angle in (0, pi) radians");
    CameraSettings camera;
    camera.fovYDegrees = float(perspective.yfov * 180.0 / kPi);
    camera.width = kDefaultWidth;
    camera.height = kDefaultWidth * 3 / 4;
    if (perspective.aspectRatio != 0.0) {
        double aspect = perspective.aspectRatio;
        if (!(aspect >= 1.0 / kDefaultWidth && aspect <= kMaxImageSide))
            fail(key + ".aspectRatio", "expected a number > 0 that gives an image");
        camera.height = std::max(1, int(std::lround(kDefaultWidth / aspect)));
        if (camera.height > kMaxImageSide) camera.height = kMaxImageSide;
    }
    IllumExtras extras(model_.cameras[c].extras_json_string, index("cameras", c), path_);
    if (auto v = extras.find("width"))
        camera.width = detail::readInteger(*v, 1, kMaxImageSide);
    if (auto v = extras.find("height"))
        camera.height = detail::readInteger(*v, 1, kMaxImageSide);
    eye = glm::dvec3(worldFromNode * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    glm::dvec3 forward = glm::dmat3(worldFromNode) * glm::dvec3(0.0, 0.0, -1.0);
    glm::dvec3 up = glm::dmat3(worldFromNode) * glm::dvec3(0.0, 1.0, 0.0);
    double forwardLength = glm::length(forward), upLength = glm::length(up);
    if (!(forwardLength > 0.0 && upLength > 0.0 && std::isfinite(forwardLength) &&
          std::isfinite(upLength) && std::isfinite(eye.x + eye.y + eye.z)) ||
        glm::length(glm::cross(forward / forwardLength, up / upLength)) < 1e-6) {
        fail(index("cameras", c), "the camera's node transform is singular");
    }
    camera.eye = Vec3(0.0f);
    camera.lookAt = Vec3(forward / forwardLength);
    camera.up = Vec3(up / upLength);
    return camera;
}

}  // namespace illum::detail
