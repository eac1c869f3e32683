// The fragment stage, after lighting.glsl, with the vertex stage's SHADING and INTERP: flat
// and Gouraud pick the colour of the side that faces the viewer, Phong shades per fragment.
#if SHADING == 0
flat in vec3 vFront;
flat in vec3 vBack;
#elif SHADING == 1
INTERP in vec3 vFront;
INTERP in vec3 vBack;
#else
INTERP in vec3 vPositionView;
INTERP in vec3 vNormalView;
#endif

layout(location = 0) out vec4 fragColour;

void main() {
#if SHADING == 2
    vec3 N = normalizeOrZero(vNormalView);
    if (uTwoSided && !gl_FrontFacing) N = -N;
    fragColour = vec4(shade(vPositionView, N), 1.0);
#else
    fragColour = vec4(gl_FrontFacing ? vFront : vBack, 1.0);
#endif
}
