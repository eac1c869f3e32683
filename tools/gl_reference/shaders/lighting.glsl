// The classic local illumination model, in eye space (viewer at the origin), per RGB channel:
//   I = emission + I_a k_a O_d
//       + sum_i f_att,i spot_i (I_d,i k_d O_d max(N.L, 0) + I_s,i k_s O_s S),
// S = max(R.V, 0)^n with R = 2 (N.L) N - L, or max(N.H, 0)^n (Blinn), and S = 0 where N.L <= 0.
// Written from the equations, not from Shadelab's code, so that the two can disagree. Both
// stages start with it; MAX_LIGHTS, LIGHT_COUNT and LIGHT_KINDS come from the prelude that
// gl_program.cpp puts before it.
const int kMaxLights = MAX_LIGHTS;
const int kPoint = 0;
const int kDirectional = 1;
const int kSpot = 2;

// LIGHT_COUNT and LIGHT_KINDS (kPoint, kDirectional or kSpot per light) are compiled in, so
// that the light loop unrolls and each light's kind is known, as a renderer's shader generator
// would make it: no loop or branch on uniforms in the hot per-pixel code.
#if LIGHT_COUNT > 0
const int kLightKinds[LIGHT_COUNT] = int[LIGHT_COUNT](LIGHT_KINDS);
#endif
uniform vec3 uLightPosition[kMaxLights];     // eye space
uniform vec3 uLightDirection[kMaxLights];    // eye space, unit, the way the light travels
uniform vec3 uLightDiffuse[kMaxLights];
uniform vec3 uLightSpecular[kMaxLights];
uniform vec3 uLightAttenuation[kMaxLights];  // (a, b, c)
uniform float uSpotCosCutoff[kMaxLights];
uniform float uSpotExponent[kMaxLights];

uniform vec3 uAmbient;
uniform float uKa;
uniform float uKd;
uniform float uKs;
uniform float uShininess;
uniform vec3 uColor;
uniform vec3 uSpecularColor;
uniform vec3 uEmission;
uniform vec4 uTerms;  // emission, ambient, diffuse, specular: 1 on, 0 off
uniform bool uBlinn;
uniform bool uTwoSided;

// The zero vector stays zero (a degenerate normal must not become NaN).
vec3 normalizeOrZero(vec3 v) {
    float len = length(v);
    return len > 0.0 ? v / len : vec3(0.0);
}

// x^e with C's conventions: x^0 = 1 for every x (GLSL leaves pow(0, 0) undefined, and
// pow(x, e) for x <= 0).
float powSafe(float x, float e) {
    if (e == 0.0) return 1.0;
    return x > 0.0 ? pow(x, e) : 0.0;
}

vec3 shade(vec3 P, vec3 N) {
    vec3 colour = uTerms.x * uEmission + uTerms.y * uAmbient * uKa * uColor;
    vec3 V = normalizeOrZero(-P);
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        vec3 L;
        float factor = 1.0;  // f_att * spot
        if (kLightKinds[i] == kDirectional) {
            L = -uLightDirection[i];
        } else {
            vec3 toLight = uLightPosition[i] - P;
            float d = length(toLight);
            L = normalizeOrZero(toLight);
            vec3 k = uLightAttenuation[i];
            // A non-positive denominator is no physical attenuation: treat it as none.
            float denominator = k.x + k.y * d + k.z * d * d;
            factor = denominator > 0.0 ? min(1.0, 1.0 / denominator) : 1.0;
            if (kLightKinds[i] == kSpot) {
                float cosAngle = dot(-L, uLightDirection[i]);
                factor *= cosAngle >= uSpotCosCutoff[i]
                              ? powSafe(max(cosAngle, 0.0), uSpotExponent[i]) : 0.0;
            }
        }
        float nDotL = dot(N, L);
        vec3 diffuse = uLightDiffuse[i] * uKd * uColor * max(nDotL, 0.0);
        float s = 0.0;
        if (nDotL > 0.0) {
            if (uBlinn) {
                vec3 H = normalizeOrZero(L + V);
                s = powSafe(max(dot(N, H), 0.0), uShininess);
            } else {
                vec3 R = 2.0 * nDotL * N - L;
                s = powSafe(max(dot(R, V), 0.0), uShininess);
            }
        }
        vec3 specular = uLightSpecular[i] * uKs * uSpecularColor * s;
        colour += factor * (uTerms.z * diffuse + uTerms.w * specular);
    }
    return clamp(colour, 0.0, 1.0);
}
