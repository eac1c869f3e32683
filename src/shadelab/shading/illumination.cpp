// Moving lights from world space to eye space for illumination.h.
#include "shadelab/shading/illumination.h"

namespace shadelab {

EyeLight toEyeSpace(const Light& light, const Mat4& viewFromWorld) {
    // A camera-space light is in eye space already.
    const Mat4 viewFromLight = light.space == LightSpace::Camera ? Mat4{} : viewFromWorld;
    EyeLight e;
    e.kind = light.kind;
    e.positionView = transformPoint(viewFromLight, light.position);
    Vec3 travelView = normalizeOrZero(transformDirection(viewFromLight, light.direction));
    e.towardLightView = -travelView;
    e.spotDirectionView = travelView;
    e.diffuse = light.diffuse;
    e.specular = light.specular;
    e.attenuation = light.attenuation;
    e.cosSpotCutoff = std::cos(radians(light.spotCutoffDeg));
    e.spotExponent = light.spotExponent;
    return e;
}

PreparedLighting prepareLighting(const LightingSetup& setup, const Material& m) {
    PreparedLighting p;
    if (setup.terms.emission) p.base += m.emission;
    if (setup.terms.ambient) p.base += setup.ambient * m.color * m.ka;
    p.kd = m.kd;
    p.ks = m.ks;
    p.shininess = m.shininess;
    if (lanes::isSquaringExponent(m.shininess)) p.wholeShininess = static_cast<int>(m.shininess);
    p.diffuse = setup.terms.diffuse;
    p.specular = setup.terms.specular;
    p.phongSpecular = setup.terms.specular && setup.specularModel == SpecularModel::Phong;
    p.lights.reserve(setup.lights.size());
    for (const EyeLight& light : setup.lights) {
        PreparedLight l;
        l.kind = light.kind;
        const Vec3 abc = light.attenuation;
        l.falloff = abc.y == 0.0f && abc.z == 0.0f ? Falloff::Constant
                    : abc.x > 0.0f && abc.y >= 0.0f && abc.z >= 0.0f
                        ? (abc.x < 1.0f ? Falloff::ClampedUsual : Falloff::Usual)
                        : Falloff::General;
        l.positionView = light.positionView;
        l.towardLightView = light.towardLightView;
        l.spotDirectionView = light.spotDirectionView;
        l.attenuation = abc;
        l.constantFactor = abc.x > 0.0f ? std::min(1.0f, 1.0f / abc.x) : 1.0f;
        l.cosSpotCutoff = light.cosSpotCutoff;
        l.spotExponent = light.spotExponent;
        l.diffuse = light.diffuse * m.color;
        l.specular = light.specular * m.specularColor;
        p.lights.push_back(l);
    }
    return p;
}

}  // namespace shadelab
