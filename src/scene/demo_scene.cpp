#include "phongrast/demo_scene.h"

#include "phongrast/procedural.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace phongrast {

Mesh makeCylinderWithoutNormals(int segments)
{
    Mesh m;
    m.name = "cylinder";
    for (int i = 0; i < segments; ++i) {
        const float a = 2.0f * float(M_PI) * float(i) / float(segments);
        m.positions.push_back({std::cos(a), 1.0f, -std::sin(a)});
        m.positions.push_back({std::cos(a), -1.0f, -std::sin(a)});
    }
    const unsigned top = unsigned(m.positions.size());
    m.positions.push_back({0.0f, 1.0f, 0.0f});
    const unsigned bottom = unsigned(m.positions.size());
    m.positions.push_back({0.0f, -1.0f, 0.0f});
    for (int i = 0; i < segments; ++i) {
        const unsigned t0 = unsigned(2 * i), b0 = t0 + 1;
        const unsigned t1 = unsigned(2 * ((i + 1) % segments)), b1 = t1 + 1;
        m.triangles.push_back({t0, b0, b1}); // side, counter-clockwise seen from outside
        m.triangles.push_back({t0, b1, t1});
        m.triangles.push_back({top, t0, t1});      // top cap, facing +Y
        m.triangles.push_back({bottom, b1, b0});   // bottom cap, facing -Y
    }
    return m;
}

Scene makeDemoScene()
{
    Scene scene;
    Material sphereMaterial;
    sphereMaterial.ka = {0.9f, 0.3f, 0.25f};
    sphereMaterial.kd = {0.8f, 0.25f, 0.2f};
    sphereMaterial.ks = glm::vec3(0.7f);
    sphereMaterial.n = 120.0f; // a tight highlight: Gouraud cannot hold it, Phong can

    const Shading shadings[3] = {Shading::Flat, Shading::Gouraud, Shading::Phong};
    const char* names[3] = {"sphere flat", "sphere gouraud", "sphere phong"};
    for (int i = 0; i < 3; ++i) {
        Mesh s = makeSphere(200); // 8 rings: coarse enough for facets to show
        s.name = names[i];
        s.material = sphereMaterial;
        s.shading = shadings[i];
        s.model = glm::scale(glm::translate(glm::mat4(1.0f), {2.5f * float(i - 1), 1.25f, 0.0f}), glm::vec3(1.05f));
        scene.meshes.push_back(std::move(s));
    }

    Material cylinderMaterial;
    cylinderMaterial.ka = {0.2f, 0.35f, 0.8f};
    cylinderMaterial.kd = {0.25f, 0.45f, 0.85f};
    cylinderMaterial.ks = glm::vec3(0.5f);
    cylinderMaterial.n = 40.0f;
    const float creases[3] = {0.0f, 45.0f, 180.0f};
    const char* cylinderNames[3] = {"cylinder crease 0", "cylinder crease 45", "cylinder crease 180"};
    for (int i = 0; i < 3; ++i) {
        Mesh c = makeCylinderWithoutNormals(20);
        c.name = cylinderNames[i];
        c.material = cylinderMaterial;
        c.shading = Shading::Phong;
        c.creaseDegrees = creases[i];
        glm::mat4 model = glm::translate(glm::mat4(1.0f), {2.5f * float(i - 1), -1.3f, 0.0f});
        model = glm::rotate(model, glm::radians(35.0f), {1.0f, 0.0f, 0.0f});
        model = glm::rotate(model, glm::radians(20.0f), {0.0f, 0.0f, 1.0f});
        c.model = glm::scale(model, {0.8f, 0.75f, 0.8f});
        scene.meshes.push_back(std::move(c));
    }

    Camera camera;
    camera.eye = {0.0f, 0.4f, 9.0f};
    camera.target = {0.0f, 0.0f, 0.0f};
    camera.up = {0.0f, 1.0f, 0.0f};
    camera.fovyDegrees = 40.0f;
    camera.near = 4.0f;
    camera.far = 14.0f;
    scene.camera = camera;

    Lighting lighting;
    lighting.ambient = glm::vec3(0.12f);
    PointLight key;
    key.position = {4.0f, 6.0f, 7.0f};
    key.intensity = glm::vec3(1.0f);
    key.c1 = 1.0f;
    key.c2 = 0.01f;
    key.c3 = 0.001f;
    lighting.points.push_back(key);
    DirectionalLight fill;
    fill.towardsLight = {-1.0f, 0.3f, 0.6f};
    fill.intensity = {0.15f, 0.18f, 0.3f};
    lighting.directionals.push_back(fill);
    scene.lighting = lighting;
    scene.background = {0.02f, 0.02f, 0.03f};
    return scene;
}

} // namespace phongrast
