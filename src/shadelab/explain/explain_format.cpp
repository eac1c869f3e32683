// An explanation as text (aligned, with the equation's numbers per channel) and as JSON
// (hand-written: the core library has no JSON library). Numbers are formatFloat's shortest text,
// which reads back as the very float; a value that is not finite is JSON's null.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "shadelab/core/text_parse.h"
#include "shadelab/explain/pixel_explain.h"
#include "shadelab/scene/scene_schema.h"

namespace shadelab {
namespace {

// ---------------------------------------------------------------------------------------------
// JSON

class Json {
public:
    std::string text;

    void key(const char* name) {
        separate();
        text += '"';
        text += name;
        text += "\":";
        fresh_ = true;
    }
    void open(char bracket) {
        separate();
        text += bracket;
        fresh_ = true;
    }
    void close(char bracket) {
        text += bracket;
        fresh_ = false;
    }
    void number(float v) {
        separate();
        text += std::isfinite(v) ? formatFloat(v) : "null";
    }
    void integer(long v) {
        separate();
        text += std::to_string(v);
    }
    void boolean(bool v) {
        separate();
        text += v ? "true" : "false";
    }
    void string(std::string_view v) {
        separate();
        text += jsonString(v);
    }
    void vec(Vec3 v) {
        open('[');
        number(v.x);
        number(v.y);
        number(v.z);
        close(']');
    }
    void vec2(Vec2 v) {
        open('[');
        number(v.x);
        number(v.y);
        close(']');
    }

private:
    // A comma before every value or key but the first of an object or array.
    void separate() {
        if (!fresh_ && !text.empty()) text += ',';
        fresh_ = false;
    }
    bool fresh_ = true;
};

std::string_view evaluatedAt(ShadingMode mode) {
    switch (mode) {
        case ShadingMode::Flat:
            return "centroid";
        case ShadingMode::Gouraud:
            return "vertices";
        case ShadingMode::Phong:
            break;
    }
    return "pixel";
}

void lightJson(Json& j, const LightTerm& t) {
    j.open('{');
    j.key("index");
    j.integer(t.index);
    j.key("type");
    j.string(nameOf(kLightKindNames, t.type));
    if (t.type != LightKind::Directional) {
        j.key("position");
        j.vec(t.position);
    }
    if (t.type != LightKind::Point) {
        j.key("direction");
        j.vec(t.direction);
    }
    j.key("I_d");
    j.vec(t.intensityDiffuse);
    j.key("I_s");
    j.vec(t.intensitySpecular);
    if (t.type != LightKind::Directional) {
        j.key("attenuation");
        j.vec(t.attenuation);
    }
    if (t.type == LightKind::Spot) {
        j.key("spot_cutoff");
        j.number(t.spotCutoffDeg);
        j.key("spot_exponent");
        j.number(t.spotExponent);
    }
    j.key("distance");
    j.number(t.distance);
    j.key("f_att");
    j.number(t.fatt);
    j.key("spot");
    j.number(t.spot);
    j.key("reached");
    j.boolean(t.reached);
    j.key("L");
    j.vec(t.L);
    j.key("R");
    j.vec(t.R);
    j.key("H");
    j.vec(t.H);
    j.key("V");
    j.vec(t.V);
    j.key("N");
    j.vec(t.N);
    j.key("NdotL");
    j.number(t.NdotL);
    j.key("RdotV");
    j.number(t.RdotV);
    j.key("NdotH");
    j.number(t.NdotH);
    j.key("diffuse");
    j.vec(t.diffuse);
    j.key("specular");
    j.vec(t.specular);
    j.close('}');
}

void lightsJson(Json& j, const std::vector<LightTerm>& lights) {
    j.key("lights");
    j.open('[');
    for (const LightTerm& t : lights) lightJson(j, t);
    j.close(']');
}

void pointJson(Json& j, const ExplainedPoint& p) {
    j.open('{');
    j.key("where");
    j.string(p.where);
    j.key("position");
    j.vec(p.position);
    j.key("normal");
    j.vec(p.normal);
    j.key("weight");
    j.number(p.weight);
    j.key("object_colour");
    j.vec(p.objectColour);
    j.key("emission");
    j.vec(p.emission);
    j.key("ambient");
    j.vec(p.ambient);
    lightsJson(j, p.lights);
    j.key("sum");
    j.vec(p.sum);
    j.key("colour");
    j.vec(p.colour);
    j.close('}');
}

void materialJson(Json& j, const Material& m) {
    j.key("material");
    j.open('{');
    j.key("ka");
    j.number(m.ka);
    j.key("kd");
    j.number(m.kd);
    j.key("ks");
    j.number(m.ks);
    j.key("shininess");
    j.number(m.shininess);
    j.key("color");
    j.vec(m.color);
    j.key("specular_color");
    j.vec(m.specularColor);
    j.key("emission");
    j.vec(m.emission);
    j.close('}');
}

}  // namespace

std::string explanationJson(const PixelExplanation& e) {
    const ExplainedSample& s = e.samples.at(static_cast<std::size_t>(e.mainSample));
    Json j;
    j.open('{');
    j.key("x");
    j.integer(e.x);
    j.key("y");
    j.integer(e.y);
    j.key("width");
    j.integer(e.width);
    j.key("height");
    j.integer(e.height);
    j.key("hit");
    j.boolean(e.hit);
    j.key("object");
    j.integer(s.object);
    j.key("triangle");
    j.integer(s.triangle);
    j.key("back_face");
    j.boolean(s.backFace);
    j.key("clipped");
    j.boolean(s.clipped);
    j.key("shading");
    j.string(nameOf(kShadingNames, e.shading));
    j.key("interpolation");
    j.string(nameOf(kInterpolationNames, e.interpolation));
    j.key("specular_model");
    j.string(nameOf(kSpecularModelNames, e.specular));
    j.key("two_sided");
    j.boolean(e.twoSided);
    j.key("srgb");
    j.boolean(e.srgb);
    j.key("ssaa");
    j.integer(e.ssaa);
    j.key("terms");
    j.open('{');
    j.key("emission");
    j.boolean(e.terms.emission);
    j.key("ambient");
    j.boolean(e.terms.ambient);
    j.key("diffuse");
    j.boolean(e.terms.diffuse);
    j.key("specular");
    j.boolean(e.terms.specular);
    j.close('}');
    j.key("background");
    j.vec(e.background);
    j.key("default_light");
    j.boolean(e.defaultLight);
    materialJson(j, s.hit ? s.material : e.material);
    if (e.hit) {
        j.key("position");
        j.vec(s.position);
        j.key("normal");
        j.vec(s.normal);
        j.key("view");
        j.vec(s.view);
        j.key("evaluated_at");
        j.string(evaluatedAt(e.shading));
        j.key("points");
        j.open('[');
        for (const ExplainedPoint& p : s.points) pointJson(j, p);
        j.close(']');
        j.key("emission");
        j.vec(s.emission);
        j.key("ambient");
        j.vec(s.ambient);
        lightsJson(j, s.lights);
    }
    j.key("total");
    j.vec(e.total);
    j.key("clamped");
    j.vec(e.clamped);
    j.key("encoded");
    j.vec(e.encoded);
    j.key("alpha");
    j.number(e.alpha);
    j.key("pixel");
    j.open('[');
    for (std::uint8_t c : e.pixel) j.integer(c);
    j.close(']');
    j.key("samples");
    j.open('[');
    for (const ExplainedSample& sample : e.samples) {
        j.open('{');
        j.key("at");
        j.vec2(sample.at);
        j.key("hit");
        j.boolean(sample.hit);
        j.key("object");
        j.integer(sample.object);
        j.key("triangle");
        j.integer(sample.triangle);
        j.key("total");
        j.vec(sample.total);
        j.key("colour");
        j.vec(sample.colour);
        j.close('}');
    }
    j.close(']');
    j.key("arrows");
    j.open('[');
    for (const ExplainArrow& a : e.arrows) {
        j.open('{');
        j.key("name");
        j.string(a.name);
        j.key("from");
        j.vec2(a.from);
        j.key("to");
        j.vec2(a.to);
        j.close('}');
    }
    j.close(']');
    j.close('}');
    return j.text;
}

// ---------------------------------------------------------------------------------------------
// Text

namespace {

std::string num(float v) {
    if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", static_cast<double>(v));
    return buffer;
}

std::string vec(Vec3 v) { return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")"; }

// A row of the per-channel table: a label and three numbers in aligned columns.
std::string row(const std::string& label, Vec3 v) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "  %-30s %12s %12s %12s\n", label.c_str(),
                  num(v.x).c_str(), num(v.y).c_str(), num(v.z).c_str());
    return buffer;
}

std::string lightName(const LightTerm& t) {
    std::string s =
        "light " + std::to_string(t.index) + " (" + std::string(nameOf(kLightKindNames, t.type));
    if (t.type != LightKind::Directional) s += " at " + vec(t.position);
    if (t.type != LightKind::Point) s += ", direction " + vec(t.direction);
    return s + ")";
}

// The light's vectors and factors, then its two terms with their factors.
void lightText(std::ostringstream& out, const LightTerm& t, bool blinn, const Material& m,
               Vec3 objectColour, const char* indent) {
    out << indent << lightName(t) << ": I_d " << vec(t.intensityDiffuse) << ", I_s "
        << vec(t.intensitySpecular) << "\n";
    out << indent << "  distance " << num(t.distance) << "  f_att " << num(t.fatt);
    if (t.type == LightKind::Spot)
        out << "  spot " << num(t.spot) << " (cutoff " << num(t.spotCutoffDeg) << " deg, exponent "
            << num(t.spotExponent) << ")";
    out << (t.reached ? "" : "  (does not reach the point: no diffuse or specular)") << "\n";
    out << indent << "  L " << vec(t.L) << "  " << (blinn ? "H " : "R ") << vec(blinn ? t.H : t.R)
        << "\n";
    out << indent << "  N.L " << num(t.NdotL) << "  " << (blinn ? "N.H " : "R.V ")
        << num(blinn ? t.NdotH : t.RdotV) << "\n";
    const float s = blinn ? t.NdotH : t.RdotV;
    out << indent << "  diffuse  = f_att spot I_d k_d O_d (N.L) = " << num(t.fatt) << " * "
        << num(t.spot) << " * I_d * " << num(m.kd) << " * " << vec(objectColour) << " * "
        << num(t.NdotL) << "\n";
    out << indent << "  specular = f_att spot I_s k_s O_s " << (blinn ? "(N.H)^n" : "(R.V)^n")
        << " = " << num(t.fatt) << " * " << num(t.spot) << " * I_s * " << num(m.ks) << " * "
        << vec(m.specularColor) << " * " << num(s < 0 ? 0.0f : s) << "^" << num(m.shininess)
        << "\n";
}

void termsTable(std::ostringstream& out, const std::vector<LightTerm>& lights, Vec3 emission,
                Vec3 ambient) {
    char header[160];
    std::snprintf(header, sizeof header, "  %-30s %12s %12s %12s\n", "", "R", "G", "B");
    out << header;
    out << row("emission E", emission);
    out << row("ambient I_a k_a O_d", ambient);
    for (const LightTerm& t : lights) {
        out << row("light " + std::to_string(t.index) + " diffuse", t.diffuse);
        out << row("light " + std::to_string(t.index) + " specular", t.specular);
    }
}

}  // namespace

std::string explanationText(const PixelExplanation& e) {
    std::ostringstream out;
    const ExplainedSample& s = e.samples.at(static_cast<std::size_t>(e.mainSample));
    const bool blinn = e.specular == SpecularModel::Blinn;
    out << "pixel " << e.x << "," << e.y << " of the " << e.width << "x" << e.height << " image";
    if (e.ssaa > 1)
        out << " (ssaa " << e.ssaa << ": " << e.ssaa * e.ssaa
            << " samples, box filtered; the centre sample at " << num(s.at.x) << "," << num(s.at.y)
            << " explained)";
    out << "\n";
    out << "shading " << nameOf(kShadingNames, e.shading) << ", interpolation "
        << nameOf(kInterpolationNames, e.interpolation) << ", specular "
        << nameOf(kSpecularModelNames, e.specular) << (blinn ? " (N.H)" : " (R.V)")
        << (e.twoSided ? ", two-sided" : ", one-sided") << (e.srgb ? ", sRGB" : ", linear")
        << " output\n";
    if (!(e.terms.emission && e.terms.ambient && e.terms.diffuse && e.terms.specular)) {
        out << "terms shown:";
        if (e.terms.emission) out << " emission";
        if (e.terms.ambient) out << " ambient";
        if (e.terms.diffuse) out << " diffuse";
        if (e.terms.specular) out << " specular";
        out << " (the others are left out)\n";
    }
    if (!e.hit) {
        out << "no surface: the background " << vec(e.background) << "\n";
    } else {
        const Material& m = s.material;
        out << "object " << s.object << ", triangle " << s.triangle
            << (s.backFace ? " (back face" : " (front face")
            << (s.backFace && e.twoSided ? ", lit with the flipped normal)" : ")") << "\n";
        out << "  position P " << vec(s.position) << "  (world space)\n";
        out << "  normal   N " << vec(s.normal) << "\n";
        out << "  viewer   V " << vec(s.view) << "\n";
        out << "material k_a " << num(m.ka) << "  k_d " << num(m.kd) << "  k_s " << num(m.ks)
            << "  n " << num(m.shininess) << "  O_d " << vec(m.color) << "  O_s "
            << vec(m.specularColor) << "  E " << vec(m.emission) << "\n";
        if (e.defaultLight) out << "(the scene has no lights: the renderer's default light)\n";
        out << "\nI = E + I_a k_a O_d + sum over lights of f_att spot (I_d k_d O_d (N.L) + I_s k_s "
               "O_s "
            << (blinn ? "(N.H)^n" : "(R.V)^n") << "), per channel\n";
        switch (e.shading) {
            case ShadingMode::Phong:
                out << "Phong: position and normal interpolated ("
                    << nameOf(kInterpolationNames, e.interpolation)
                    << "), the model evaluated at the pixel\n\n";
                break;
            case ShadingMode::Flat:
                out << "flat: the model evaluated once for the triangle, at its centroid "
                    << vec(s.points.at(0).position) << " with the face normal\n\n";
                break;
            case ShadingMode::Gouraud:
                out << "Gouraud: the model evaluated at the three vertices, each clamped to [0, "
                       "1], "
                       "and the colours interpolated ("
                    << nameOf(kInterpolationNames, e.interpolation) << " weights)\n\n";
                break;
        }
        if (e.shading == ShadingMode::Gouraud) {
            for (const ExplainedPoint& p : s.points) {
                out << p.where << " at " << vec(p.position) << ", N " << vec(p.normal)
                    << ", weight " << num(p.weight) << "\n";
                for (const LightTerm& t : p.lights)
                    lightText(out, t, blinn, m, p.objectColour, "  ");
                if (!p.lights.empty() || p.ambient.x != 0 || p.emission.x != 0)
                    termsTable(out, p.lights, p.emission, p.ambient);
                out << row("sum", p.sum);
                out << row("colour (clamped)", p.colour) << "\n";
            }
            out << "at the pixel (the vertices' terms weighted):\n";
            termsTable(out, s.lights, s.emission, s.ambient);
            out << row("total (interpolated colours)", e.total);
        } else {
            const ExplainedPoint& p = s.points.at(0);
            for (const LightTerm& t : s.lights) lightText(out, t, blinn, m, p.objectColour, "");
            out << "\n";
            termsTable(out, s.lights, s.emission, s.ambient);
            out << row(e.ssaa > 1 ? "sum (centre sample)" : "total", s.total);
        }
    }
    if (e.ssaa > 1 || !e.hit) {
        if (e.ssaa > 1) {
            int hits = 0;
            for (const ExplainedSample& sample : e.samples) hits += sample.hit ? 1 : 0;
            out << "\nthe " << e.samples.size() << " samples (" << hits
                << " on a surface), box filtered:\n";
        }
        out << row(e.ssaa > 1 ? "total (mean of the samples)" : "total", e.total);
    }
    if (e.hasAlpha) out << row("(straight colour; alpha " + num(e.alpha) + ")", e.total);
    out << row("clamped to [0, 1]", e.clamped);
    out << row(e.srgb ? "sRGB encoded" : "encoded (linear)", e.encoded);
    char pixel[160];
    std::snprintf(pixel, sizeof pixel, "  %-30s %12d %12d %12d", "pixel (x 255, rounded)",
                  e.pixel[0], e.pixel[1], e.pixel[2]);
    out << pixel;
    if (e.hasAlpha) out << "  alpha " << static_cast<int>(e.pixel[3]);
    out << "\n";
    return out.str();
}

}  // namespace shadelab
