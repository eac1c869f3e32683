// Small fixed-size vector and matrix types used by every layer. Column vectors, column-major
// 4x4 matrices (as in OpenGL), right-handed spaces, float throughout.
#pragma once

#include <cmath>

namespace shadelab {

struct Vec2 {
    float x = 0, y = 0;
};

struct Vec3 {
    float x = 0, y = 0, z = 0;

    constexpr Vec3() = default;
    constexpr Vec3(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}
    constexpr explicit Vec3(float v) : x(v), y(v), z(v) {}

    constexpr float& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
    constexpr float operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(Vec3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
constexpr Vec3 operator*(float s, Vec3 a) { return a * s; }
constexpr Vec3 operator/(Vec3 a, float s) { return {a.x / s, a.y / s, a.z / s}; }
// Component-wise product: how colours combine (intensity times reflectance, per channel).
constexpr Vec3 operator*(Vec3 a, Vec3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
constexpr Vec3& operator+=(Vec3& a, Vec3 b) { return a = a + b; }
constexpr Vec3& operator-=(Vec3& a, Vec3 b) { return a = a - b; }
constexpr Vec3& operator*=(Vec3& a, float s) { return a = a * s; }
constexpr bool operator==(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

constexpr float dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(Vec3 a, Vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float length(Vec3 a) { return std::sqrt(dot(a, a)); }

inline bool isFinite(Vec3 a) {
    return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

// a times the power of two that brings its largest component into [0.5, 1), or zero when a is
// zero or not finite. The scaling is exact, so a direction or length computed from the result
// is the one computed from a wherever squaring a's components neither underflows nor overflows,
// and right where it would (lengths beyond about 1e19 or below 1e-19).
Vec3 scaledToUnitRange(Vec3 a);

// length(a) for any finite a, with no overflow or underflow in the squares.
float lengthOfAny(Vec3 a);

// Unit vector along a; the zero vector (or a non-finite one) maps to zero so that degenerate
// input never turns into NaN downstream. Lengths where the squares would overflow or underflow
// (a camera 1e20 away, edges of 1e-20) take the scaled path, so the result is always unit or
// zero.
Vec3 normalizeOrZeroScaled(Vec3 a);
inline Vec3 normalizeOrZero(Vec3 a) {
    float len = length(a);
    if (len >= 0x1p-60f && len <= 0x1p60f) return a / len;
    return normalizeOrZeroScaled(a);
}

constexpr Vec3 minComponents(Vec3 a, Vec3 b) {
    return {a.x < b.x ? a.x : b.x, a.y < b.y ? a.y : b.y, a.z < b.z ? a.z : b.z};
}
constexpr Vec3 maxComponents(Vec3 a, Vec3 b) {
    return {a.x > b.x ? a.x : b.x, a.y > b.y ? a.y : b.y, a.z > b.z ? a.z : b.z};
}

struct Vec4 {
    float x = 0, y = 0, z = 0, w = 0;

    constexpr Vec4() = default;
    constexpr Vec4(float x_, float y_, float z_, float w_) : x(x_), y(y_), z(z_), w(w_) {}
    constexpr Vec4(Vec3 v, float w_) : x(v.x), y(v.y), z(v.z), w(w_) {}

    constexpr Vec3 xyz() const { return {x, y, z}; }
};

constexpr Vec4 operator+(Vec4 a, Vec4 b) { return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w}; }
constexpr Vec4 operator-(Vec4 a, Vec4 b) { return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w}; }
constexpr Vec4 operator*(Vec4 a, float s) { return {a.x * s, a.y * s, a.z * s, a.w * s}; }

// 4x4 matrix, column-major: m[column][row]. Transforms column vectors: v' = M v.
struct Mat4 {
    float m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};

    static constexpr Mat4 identity() { return {}; }
    constexpr float& at(int row, int column) { return m[column][row]; }
    constexpr float at(int row, int column) const { return m[column][row]; }
};

constexpr Mat4 operator*(const Mat4& a, const Mat4& b) {
    Mat4 r;
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) {
            float s = 0;
            for (int k = 0; k < 4; ++k) s += a.at(row, k) * b.at(k, c);
            r.at(row, c) = s;
        }
    return r;
}

constexpr Vec4 operator*(const Mat4& a, Vec4 v) {
    return {a.at(0, 0) * v.x + a.at(0, 1) * v.y + a.at(0, 2) * v.z + a.at(0, 3) * v.w,
            a.at(1, 0) * v.x + a.at(1, 1) * v.y + a.at(1, 2) * v.z + a.at(1, 3) * v.w,
            a.at(2, 0) * v.x + a.at(2, 1) * v.y + a.at(2, 2) * v.z + a.at(2, 3) * v.w,
            a.at(3, 0) * v.x + a.at(3, 1) * v.y + a.at(3, 2) * v.z + a.at(3, 3) * v.w};
}

// Point (w = 1) and direction (w = 0) transforms by the affine part of a matrix.
constexpr Vec3 transformPoint(const Mat4& a, Vec3 p) { return (a * Vec4(p, 1.0f)).xyz(); }
constexpr Vec3 transformDirection(const Mat4& a, Vec3 d) { return (a * Vec4(d, 0.0f)).xyz(); }

Mat4 translation(Vec3 t);
Mat4 scaling(Vec3 s);
// Rotation by angleDeg degrees about axis (right-handed: counter-clockwise looking down the axis).
Mat4 rotation(Vec3 axis, float angleDeg);
Mat4 transpose(const Mat4& a);
// General inverse; returns false (and leaves out untouched) for a singular matrix.
bool invert(const Mat4& a, Mat4& out);
// Matrix for normals: inverse transpose of the upper 3x3 (so normals stay perpendicular under
// non-uniform scale). Falls back to a itself when the 3x3 part is singular.
Mat4 normalMatrix(const Mat4& a);

// viewFromWorld for a camera at eye looking at target (gluLookAt): the camera looks down -Z.
Mat4 lookAt(Vec3 eye, Vec3 target, Vec3 up);
// clipFromView, OpenGL convention (gluPerspective): z_ndc in [-1, 1] between near and far.
Mat4 perspective(float fovYDeg, float aspect, float nearPlane, float farPlane);
// clipFromView, OpenGL convention (glOrtho) for a view height x (height * aspect) centred on the
// view axis: w = 1, z_ndc in [-1, 1] between near and far.
Mat4 orthographic(float height, float aspect, float nearPlane, float farPlane);

constexpr float kPi = 3.14159265358979323846f;
constexpr float radians(float deg) { return deg * (kPi / 180.0f); }
constexpr float degrees(float rad) { return rad * (180.0f / kPi); }

}  // namespace shadelab
