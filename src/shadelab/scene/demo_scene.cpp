// The built-in demo scene (demo_scene.h).
#include "shadelab/scene/demo_scene.h"

namespace shadelab {

Scene demoScene() {
    Scene scene;
    scene.ambient = {0.5f, 0.55f, 0.7f};  // a cool sky-like fill, so shadowed sides stay blue
    scene.options.background = {0.04f, 0.05f, 0.08f};

    // A high-tessellation sphere so that Phong and Gouraud differ only in the highlight.
    SceneObject sphere;
    sphere.mesh = "sphere:48:96";
    sphere.worldFromObject = translation({-1.1f, 0.0f, 0.0f});
    sphere.material.color = {0.85f, 0.16f, 0.12f};
    sphere.material.kd = 0.7f;
    sphere.material.ks = 0.6f;
    sphere.material.shininess = 64.0f;
    scene.objects.push_back(sphere);

    // Metals tint their highlight: a gold specular colour and a broad exponent. The tilt keeps
    // the hole visible whichever axis the primitive is built around.
    SceneObject torus;
    torus.mesh = "torus:0.75:0.3";
    torus.worldFromObject =
        translation({1.3f, -0.15f, 0.0f}) * rotation({1, 0, 0}, 60.0f) * rotation({0, 0, 1}, 20.0f);
    torus.material.color = {1.0f, 0.72f, 0.3f};
    torus.material.specularColor = {1.0f, 0.85f, 0.5f};
    torus.material.kd = 0.5f;
    torus.material.ks = 0.8f;
    torus.material.shininess = 24.0f;
    scene.objects.push_back(torus);

    // An emissive bead: lit by nothing, it shows the emission term alone.
    SceneObject bead;
    bead.mesh = "sphere:24:48";
    bead.worldFromObject = translation({0.15f, -0.75f, 1.2f}) * scaling(Vec3(0.25f));
    bead.material.color = {0.2f, 0.9f, 0.8f};
    bead.material.kd = 0.2f;
    bead.material.ks = 0.3f;
    bead.material.emission = {0.1f, 0.55f, 0.5f};
    scene.objects.push_back(bead);

    // The ground is a flattened cube rather than a plane so that it faces up whatever the
    // primitive's own orientation; its top sits at y = -1, where the sphere rests.
    SceneObject ground;
    ground.mesh = "cube";
    ground.worldFromObject = translation({0.0f, -1.05f, 0.0f}) * scaling({5.0f, 0.05f, 5.0f});
    ground.material.color = {0.55f, 0.57f, 0.6f};
    ground.material.kd = 0.8f;
    ground.material.ks = 0.05f;
    ground.material.shininess = 8.0f;
    scene.objects.push_back(ground);

    // Warm key, cool fill, magenta rim; the attenuation dims each with distance (f_att).
    Light key;
    key.position = {-3.0f, 4.0f, 4.0f};
    key.diffuse = {1.4f, 1.2f, 1.0f};  // above 1: f_att brings it back down at the objects
    key.specular = {1.0f, 0.95f, 0.9f};
    key.attenuation = {1.0f, 0.02f, 0.01f};
    scene.lights.push_back(key);

    Light fill;
    fill.position = {4.0f, 2.0f, 3.0f};
    fill.diffuse = {0.3f, 0.45f, 0.9f};
    fill.specular = {0.3f, 0.45f, 0.9f};
    fill.attenuation = {1.0f, 0.05f, 0.02f};
    scene.lights.push_back(fill);

    Light rim;
    rim.position = {0.0f, 3.0f, -4.0f};
    rim.diffuse = {0.8f, 0.3f, 0.55f};
    rim.specular = {0.8f, 0.3f, 0.55f};
    rim.attenuation = {1.0f, 0.05f, 0.02f};
    scene.lights.push_back(rim);

    // Framing the bounds would be dominated by the wide ground slab; aim at the objects.
    Camera camera;
    camera.eye = {0.0f, 1.8f, 6.2f};
    camera.target = {0.1f, -0.25f, 0.0f};
    camera.fovYDeg = 40.0f;
    camera.nearPlane = 0.5f;
    camera.farPlane = 30.0f;
    scene.camera = camera;
    scene.fovYDeg = camera.fovYDeg;
    return scene;
}

}  // namespace shadelab
