// Matrix constructors and inverses for vec_math.h.
#include "shadelab/core/vec_math.h"

#include <algorithm>

namespace shadelab {

Mat4 translation(Vec3 t) {
    Mat4 r;
    r.at(0, 3) = t.x;
    r.at(1, 3) = t.y;
    r.at(2, 3) = t.z;
    return r;
}

Mat4 scaling(Vec3 s) {
    Mat4 r;
    r.at(0, 0) = s.x;
    r.at(1, 1) = s.y;
    r.at(2, 2) = s.z;
    return r;
}

Mat4 rotation(Vec3 axis, float angleDeg) {
    Vec3 a = normalizeOrZero(axis);
    float c = std::cos(radians(angleDeg)), s = std::sin(radians(angleDeg)), t = 1.0f - c;
    Mat4 r;
    // Rodrigues' rotation formula in matrix form.
    r.at(0, 0) = t * a.x * a.x + c;
    r.at(0, 1) = t * a.x * a.y - s * a.z;
    r.at(0, 2) = t * a.x * a.z + s * a.y;
    r.at(1, 0) = t * a.x * a.y + s * a.z;
    r.at(1, 1) = t * a.y * a.y + c;
    r.at(1, 2) = t * a.y * a.z - s * a.x;
    r.at(2, 0) = t * a.x * a.z - s * a.y;
    r.at(2, 1) = t * a.y * a.z + s * a.x;
    r.at(2, 2) = t * a.z * a.z + c;
    return r;
}

Mat4 transpose(const Mat4& a) {
    Mat4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.at(i, j) = a.at(j, i);
    return r;
}

bool invert(const Mat4& a, Mat4& out) {
    // Gauss-Jordan elimination with partial pivoting, in double for accuracy.
    double m[4][8];
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            m[r][c] = static_cast<double>(a.at(r, c));
            m[r][c + 4] = (r == c) ? 1.0 : 0.0;
        }
    for (int col = 0; col < 4; ++col) {
        int pivot = col;
        for (int r = col + 1; r < 4; ++r)
            if (std::fabs(m[r][col]) > std::fabs(m[pivot][col])) pivot = r;
        if (std::fabs(m[pivot][col]) < 1e-30) return false;
        if (pivot != col)
            for (int c = 0; c < 8; ++c) std::swap(m[pivot][c], m[col][c]);
        double inv = 1.0 / m[col][col];
        for (int c = 0; c < 8; ++c) m[col][c] *= inv;
        for (int r = 0; r < 4; ++r) {
            if (r == col) continue;
            double f = m[r][col];
            if (f == 0.0) continue;
            for (int c = 0; c < 8; ++c) m[r][c] -= f * m[col][c];
        }
    }
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out.at(r, c) = static_cast<float>(m[r][c + 4]);
    return true;
}

Mat4 normalMatrix(const Mat4& a) {
    Mat4 linear = a;
    for (int i = 0; i < 3; ++i) {
        linear.at(i, 3) = 0;
        linear.at(3, i) = 0;
    }
    linear.at(3, 3) = 1;
    Mat4 inv;
    if (!invert(linear, inv)) return linear;
    return transpose(inv);
}

Mat4 lookAt(Vec3 eye, Vec3 target, Vec3 up) {
    Vec3 forward = normalizeOrZero(target - eye);
    Vec3 side = normalizeOrZero(cross(forward, up));
    Vec3 trueUp = cross(side, forward);
    Mat4 r;
    r.at(0, 0) = side.x;
    r.at(0, 1) = side.y;
    r.at(0, 2) = side.z;
    r.at(1, 0) = trueUp.x;
    r.at(1, 1) = trueUp.y;
    r.at(1, 2) = trueUp.z;
    r.at(2, 0) = -forward.x;
    r.at(2, 1) = -forward.y;
    r.at(2, 2) = -forward.z;
    r.at(0, 3) = -dot(side, eye);
    r.at(1, 3) = -dot(trueUp, eye);
    r.at(2, 3) = dot(forward, eye);
    return r;
}

Vec3 scaledToUnitRange(Vec3 a) {
    float largest = std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(a.z)});
    if (!(largest > 0.0f) || !std::isfinite(largest)) return {};
    int exponent;
    std::frexp(largest, &exponent);
    // In two steps: for a denormal largest component 2^-exponent alone would overflow.
    return a * std::ldexp(1.0f, -exponent / 2) * std::ldexp(1.0f, exponent / 2 - exponent);
}

Vec3 normalizeOrZeroScaled(Vec3 a) {
    Vec3 scaled = scaledToUnitRange(a);  // zero for a zero or non-finite a
    float len = length(scaled);
    if (!(len > 0.0f)) return {};
    return scaled / len;
}

float lengthOfAny(Vec3 a) {
    float len = length(a);
    if (len >= 0x1p-60f && len <= 0x1p60f) return len;
    float largest = std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(a.z)});
    if (largest == 0.0f || !std::isfinite(largest)) return len;  // 0, inf or NaN
    int exponent;
    std::frexp(largest, &exponent);
    return std::ldexp(length(scaledToUnitRange(a)), exponent);
}

Mat4 perspective(float fovYDeg, float aspect, float nearPlane, float farPlane) {
    float f = 1.0f / std::tan(radians(fovYDeg) * 0.5f);
    Mat4 r;
    r.at(0, 0) = f / aspect;
    r.at(1, 1) = f;
    r.at(2, 2) = (farPlane + nearPlane) / (nearPlane - farPlane);
    // Divided before multiplying: 2 * far * near overflows float once both pass about 1e19,
    // which a camera framed on a mesh of such coordinates does.
    r.at(2, 3) = 2.0f * farPlane * (nearPlane / (nearPlane - farPlane));
    r.at(3, 2) = -1.0f;
    r.at(3, 3) = 0.0f;
    return r;
}

Mat4 orthographic(float height, float aspect, float nearPlane, float farPlane) {
    Mat4 r;  // identity: w = 1
    r.at(0, 0) = 2.0f / (height * aspect);
    r.at(1, 1) = 2.0f / height;
    r.at(2, 2) = 2.0f / (nearPlane - farPlane);
    r.at(2, 3) = (farPlane + nearPlane) / (nearPlane - farPlane);
    return r;
}

}  // namespace shadelab
