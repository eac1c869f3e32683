// The figures of the gallery, in order, and figures 1-6: the illumination model's terms (diffuse,
// ambient, specular, attenuation, the terms one by one, coloured lights). Each function reads
// its base scene from scenes/gallery/, changes one parameter per panel as the table at its top
// says, renders the panels with render(), and adds derived panels where the figure needs them.
// Figures 7-12 are in shading_figures.cpp.
#include "shadelab/gallery/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "shadelab/core/error.h"
#include "shadelab/gallery/figure_panels.h"
#include "shadelab/image/image_compare.h"

namespace shadelab {
namespace {

using detail::figureBase;
using detail::num;
using detail::PanelRenderer;

// --- 1. Diffuse reflection ------------------------------------------------------------------

Figure diffuseFigure(const GalleryOptions& options) {
    const double kdValues[] = {0.4, 0.55, 0.7, 0.85, 1.0};
    Figure f = figureBase("01_diffuse", "01_diffuse.toml", "1. Diffuse reflection, no ambient");
    PanelRenderer r(options);
    Scene base = r.load(f.sceneFile);
    FigureSection s;
    s.columns = 5;
    for (double kd : kdValues) {
        Scene scene = base;
        scene.objects[0].material.kd = static_cast<float>(kd);
        s.panels.push_back({r.render(scene), "k_d = " + num(kd)});
    }
    f.sections.push_back(std::move(s));
    f.caption =
        "Diffuse (Lambertian) reflection I = I_d k_d (N.L) alone, with k_a = 0 and k_s = 0, for "
        "k_d = 0.4, 0.55, 0.7, 0.85 and 1.0 (a white point light at (-4, 4, 6), Phong shading, "
        "linear output). The brightness at every point scales with k_d; it depends on the angle "
        "between the normal and the light only, not on the viewer, and where N.L <= 0 the "
        "sphere is black because there is no ambient term.";
    return f;
}

// --- 2. Ambient and diffuse -----------------------------------------------------------------

Figure ambientFigure(const GalleryOptions& options) {
    const double kaValues[] = {0.0, 0.15, 0.3, 0.45, 0.6};
    Figure f = figureBase("02_ambient_diffuse", "02_ambient_diffuse.toml",
                          "2. Ambient and diffuse reflection, k_d = 0.4");
    PanelRenderer r(options);
    Scene base = r.load(f.sceneFile);
    FigureSection s;
    s.columns = 5;
    for (double ka : kaValues) {
        Scene scene = base;
        scene.objects[0].material.ka = static_cast<float>(ka);
        s.panels.push_back({r.render(scene), "k_a = " + num(ka)});
    }
    f.sections.push_back(std::move(s));
    f.caption =
        "I = I_a k_a + I_d k_d (N.L) with k_d = 0.4, I_a = 1 and k_a = 0, 0.15, 0.3, 0.45, 0.6. "
        "The light is to the left, so the right of the sphere is lit by the ambient term alone: "
        "a constant k_a everywhere, which lifts the unlit side out of the black background but "
        "carries no shape, and flattens the lit side as it grows.";
    return f;
}

// --- 3. Specular: k_s against n, Phong and Blinn --------------------------------------------

Figure specularFigure(const GalleryOptions& options) {
    const double ksValues[] = {0.1, 0.25, 0.5};
    const double nValues[] = {3, 5, 10, 27, 200};
    Figure f = figureBase("03_specular", "03_specular.toml",
                          "3. Specular reflection: k_s (rows) against shininess n (columns)");
    f.sectionsPerRow = 2;
    PanelRenderer r(options);
    Scene base = r.load(f.sceneFile);
    for (SpecularModel model : {SpecularModel::Phong, SpecularModel::Blinn}) {
        FigureSection s;
        s.heading = model == SpecularModel::Phong ? "Phong: (R.V)^n" : "Blinn: (N.H)^n";
        s.columns = 5;
        for (double ks : ksValues) {
            s.rowLabels.push_back("k_s\n" + num(ks));
            for (double n : nValues) {
                Scene scene = base;
                scene.options.specular = model;
                scene.objects[0].material.ks = static_cast<float>(ks);
                scene.objects[0].material.shininess = static_cast<float>(n);
                s.panels.push_back({r.render(scene), "n=" + num(n)});
            }
        }
        f.sections.push_back(std::move(s));
    }
    f.caption =
        "The specular term I_s k_s cos^n(alpha) on a dim red diffuse sphere (k_d = 0.35, "
        "k_a = 0.1) for k_s = 0.1, 0.25, 0.5 (rows) and n = 3, 5, 10, 27, 200 (columns); left "
        "with Phong's R.V, right with Blinn's half vector N.H (render.specular = \"blinn\"). "
        "k_s sets the highlight's brightness, n its sharpness. The highlight is white because "
        "the specular colour O_s is white. For the same n, N.H falls off more slowly than R.V "
        "(the angle to H is about half the angle between R and V), so Blinn's highlights are "
        "larger: Blinn needs about four times the exponent for the same size.";
    return f;
}

// --- 4. Attenuation ---------------------------------------------------------------------------

Figure attenuationFigure(const GalleryOptions& options) {
    const double distances[] = {2, 3, 4, 6, 8};
    const Vec3 coefficients[] = {{1, 0, 0}, {0, 0.5f, 0}, {0, 0, 0.25f}, {0.5f, 0.2f, 0.05f}};
    Figure f = figureBase("04_attenuation", "04_attenuation.toml",
                          "4. Attenuation: light at growing distance d, rows (a, b, c)");
    PanelRenderer r(options);
    Scene base = r.load(f.sceneFile);
    FigureSection s;
    s.columns = 5;
    Vec3 direction = normalizeOrZero({-1, 1, 2});
    for (Vec3 abc : coefficients) {
        s.rowLabels.push_back("(" + num(abc.x) + ", " + num(abc.y) + ",\n " + num(abc.z) + ")");
        for (double d : distances) {
            Scene scene = base;
            scene.lights[0].position = direction * static_cast<float>(d);
            scene.lights[0].attenuation = abc;
            s.panels.push_back({r.render(scene), "d = " + num(d)});
        }
    }
    f.sections.push_back(std::move(s));
    f.caption =
        "The same sphere with its one light moved away along (-1, 1, 2) to d = 2, 3, 4, 6 and 8 "
        "units from the centre, one row per (a, b, c) of f_att = min(1, 1/(a + b d + c d^2)), "
        "where d is the distance from the light to the lit point. (1, 0, 0): no attenuation, "
        "the image hardly changes. (0, 0.5, 0): linear fall-off. (0, 0, 0.25): the physical "
        "inverse square, which darkens fastest. (0.5, 0.2, 0.05): constant, linear and "
        "quadratic terms together, a softer fall-off that the user can tune by trial and "
        "error, as the lecture's 'providing control' suggests.";
    return f;
}

// --- 5. The terms one by one on a real mesh -------------------------------------------------

Figure termsFigure(const GalleryOptions& options) {
    Figure f = figureBase("05_terms", "05_terms.toml", "5. Ambient, + diffuse, + specular");
    PanelRenderer r(options);
    Scene base = r.load(f.sceneFile);
    std::string meshName = base.objects[0].mesh;
    bool haveBunny = std::filesystem::exists(meshName);
    if (!haveBunny) base.objects[0].mesh = "torus:1:0.4";
    struct Step {
        TermMask terms;
        const char* label;
    };
    const Step steps[] = {{{false, true, false, false}, "ambient"},
                          {{false, true, true, false}, "+ diffuse"},
                          {{false, true, true, true}, "+ specular"}};
    FigureSection s;
    s.columns = 3;
    for (const Step& step : steps) {
        Scene scene = base;
        scene.options.terms = step.terms;
        s.panels.push_back({r.render(scene), step.label});
    }
    f.sections.push_back(std::move(s));
    f.caption =
        std::string(haveBunny ? "The Stanford bunny (" + meshName + ", 35,947 vertices)"
                              : "A torus (the Stanford bunny, " + meshName +
                                    ", is not installed on this machine: install Debian's "
                                    "glmark2-data to see it)") +
        " with the terms of the model added one by one (render.terms): the ambient term "
        "I_a k_a O_d alone is one flat colour and shows only the silhouette; adding the diffuse "
        "term I_d k_d O_d (N.L) shows the shape; adding the specular term I_s k_s (R.V)^n "
        "(k_s = 0.5, n = 24) adds the view-dependent highlights.";
    return f;
}

// --- 6. Several coloured lights -------------------------------------------------------------

Figure lightsFigure(const GalleryOptions& options) {
    Figure f = figureBase("06_coloured_lights", "06_coloured_lights.toml",
                          "6. One ambient and three coloured point lights");
    PanelRenderer r(options);
    Scene base = r.load(f.sceneFile);
    FigureSection all, alone;
    all.heading = "all lights";
    alone.heading = "each alone";
    alone.columns = 4;
    all.panels.push_back({r.render(base), "all"});
    Scene ambientOnly = base;
    ambientOnly.options.terms = {false, true, false, false};
    alone.panels.push_back({r.render(ambientOnly), "ambient"});
    const char* names[] = {"red", "green", "blue"};
    for (std::size_t i = 0; i < base.lights.size() && i < 3; ++i) {
        Scene scene = base;
        scene.ambient = {0, 0, 0};
        scene.lights = {base.lights[i]};
        alone.panels.push_back({r.render(scene), names[i]});
    }
    f.sections.push_back(std::move(all));
    f.sections.push_back(std::move(alone));
    f.sectionsPerRow = 2;
    f.caption =
        "A white torus lit by one ambient light (I_a = 0.25, k_a = 0.5) and three point lights, "
        "red from "
        "the upper left, green from the upper right and blue from the front (0.7 each). Left: "
        "all together. Right: the ambient light alone, then each point light alone. The model "
        "adds the contributions of the lights per channel, so the left image is the sum of the "
        "four on the right (to within rounding): where red and green overlap the surface is "
        "yellow, and each light has its own coloured highlight.";
    return f;
}

}  // namespace

const std::vector<FigureSpec>& galleryFigures() {
    static const std::vector<FigureSpec> figures = {
        {"01_diffuse", diffuseFigure},
        {"02_ambient_diffuse", ambientFigure},
        {"03_specular", specularFigure},
        {"04_attenuation", attenuationFigure},
        {"05_terms", termsFigure},
        {"06_coloured_lights", lightsFigure},
        {"07_shading_methods", detail::shadingFigure},
        {"08_gouraud_highlight", detail::highlightFigure},
        {"09_mach_bands", detail::machFigure},
        {"10_interpolation", detail::interpolationFigure},
        {"11_tjunction", detail::tjunctionFigure},
        {"12_vertex_normals", detail::vertexNormalsFigure},
    };
    return figures;
}

Figure makeFigure(const std::string& name, const GalleryOptions& options) {
    for (const FigureSpec& spec : galleryFigures())
        if (spec.name == name) return spec.make(options);
    throw Error(ErrorKind::Usage, "unknown figure '" + name + "'");
}

}  // namespace shadelab
