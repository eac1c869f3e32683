// Moving lights from world space to eye space for illumination.h.
#include "shadelab/shading/illumination.h"

namespace shadelab {

EyeLight toEyeSpace(const Light& light, const Mat4& viewFromWorld) {
    EyeLight e;
    e.kind = light.kind;
    e.positionView = transformPoint(viewFromWorld, light.position);
    Vec3 travelView = normalizeOrZero(transformDirection(viewFromWorld, light.direction));
    e.towardLightView = -travelView;
    e.spotDirectionView = travelView;
    e.diffuse = light.diffuse;
    e.specular = light.specular;
    e.attenuation = light.attenuation;
    e.cosSpotCutoff = std::cos(radians(light.spotCutoffDeg));
    e.spotExponent = light.spotExponent;
    return e;
}

}  // namespace shadelab
