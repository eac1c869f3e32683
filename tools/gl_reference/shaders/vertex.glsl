// The vertex stage, after lighting.glsl. SHADING is 0 flat, 1 Gouraud, 2 Phong; INTERP is the
// qualifier of the interpolated varyings (smooth, or noperspective for screen interpolation).
layout(location = 0) in vec3 aPosition;    // object space
#if SHADING == 0
layout(location = 2) in vec3 aFaceNormal;  // object space, this triangle's unit face normal
layout(location = 3) in vec3 aCentroid;    // object space, this triangle's centroid
#else
layout(location = 1) in vec3 aNormal;      // object space, vertex normal
#endif

uniform mat4 uViewFromObject;
uniform mat3 uNormalViewFromObject;  // normalMatrix(viewFromObject)
uniform mat4 uClipFromView;

#if SHADING == 0
flat out vec3 vFront;
flat out vec3 vBack;
#elif SHADING == 1
INTERP out vec3 vFront;
INTERP out vec3 vBack;
#else
INTERP out vec3 vPositionView;
INTERP out vec3 vNormalView;
#endif

void main() {
    vec4 positionView = uViewFromObject * vec4(aPosition, 1.0);
    gl_Position = uClipFromView * positionView;
#if SHADING == 0
    // Once per triangle: every vertex of it carries the same centroid and face normal, so the
    // three evaluations are identical and the flat varyings hold the triangle's colour.
    vec3 P = (uViewFromObject * vec4(aCentroid, 1.0)).xyz;
    vec3 N = normalizeOrZero(uNormalViewFromObject * aFaceNormal);
    vFront = shade(P, N);
    vBack = uTwoSided ? shade(P, -N) : vFront;
#elif SHADING == 1
    vec3 N = normalizeOrZero(uNormalViewFromObject * aNormal);
    vFront = shade(positionView.xyz, N);
    vBack = uTwoSided ? shade(positionView.xyz, -N) : vFront;
#else
    vPositionView = positionView.xyz;
    vNormalView = normalizeOrZero(uNormalViewFromObject * aNormal);
#endif
}
