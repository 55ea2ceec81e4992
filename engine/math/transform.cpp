#include "engine/math/transform.h"

#include <glm/gtc/matrix_transform.hpp>

namespace illum {

Mat4 worldFromObject(const Transform& transform) {
    Mat4 m = glm::translate(Mat4(1.0f), transform.translate);
    m = glm::rotate(m, radians(transform.rotateDegrees.z), Vec3(0, 0, 1));
    m = glm::rotate(m, radians(transform.rotateDegrees.y), Vec3(0, 1, 0));
    m = glm::rotate(m, radians(transform.rotateDegrees.x), Vec3(1, 0, 0));
    return glm::scale(m, transform.scale);
}

}  // namespace illum
