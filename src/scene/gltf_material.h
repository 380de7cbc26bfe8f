// glTF's physically based materials in the Phong model of PHONG_SPEC.md
// (docs/SCENE_FORMAT.md has the table). Pure functions of the factors, so
// that the mapping is tested by value.
//
// Metallic-roughness (glTF core), with the glTF defaults:
//   kd = base.rgb (1 - metallic)            Lambert part: metals have none
//   F0 = mix(0.04, base.rgb, metallic)      reflectance at normal incidence
//   n  = exponentOfRoughness(roughness)
//   ks = min(F0 (n + 2) / 2, 1)             the energy-normalised Phong lobe
//                                           ((n + 2) / 2pi, times pi as the
//                                           model's Lambert term has no 1/pi),
//                                           so smooth surfaces get bright,
//                                           tight highlights and rough ones
//                                           dim, broad ones, as under PBR
//   ka = 0.1 base.rgb                       the quick-look ambient share; base
//                                           colour, not kd, as a metal
//                                           reflects its surroundings in it
//   ke = emissiveFactor * KHR_materials_emissive_strength
// KHR_materials_pbrSpecularGlossiness: kd = diffuseFactor.rgb, F0 =
// specularFactor, roughness = 1 - glossinessFactor, then n, ks and ka = 0.1
// kd as above.
#pragma once

#include "phongrast/scene.h"

namespace phongrast {

struct GltfMetallicRoughness {
    glm::vec3 baseColor{1.0f};
    float metallic = 1.0f, roughness = 1.0f;
    glm::vec3 emissive{0.0f};
    float emissiveStrength = 1.0f;
};

struct GltfSpecularGlossiness {
    glm::vec3 diffuse{1.0f};
    glm::vec3 specular{1.0f};
    float glossiness = 1.0f;
    glm::vec3 emissive{0.0f};
    float emissiveStrength = 1.0f;
};

// The Phong exponent of a microfacet roughness: with alpha = roughness^2
// (glTF's perceptual roughness), the Blinn-Phong exponent whose lobe matches
// Beckmann's is 2 / alpha^2 - 2 (Walter et al. 2007); a Phong lobe about the
// reflection is about four times as wide as a Blinn-Phong lobe about the half
// vector of the same exponent, so n = (2 / alpha^2 - 2) / 4, kept within
// [1, 4096] (roughness 1 gives 1, 0.5 gives 7.5, 0 gives 4096). Roughness is
// clamped to [0, 1] first.
float exponentOfRoughness(float roughness);

Material phongOf(const GltfMetallicRoughness& m);
Material phongOf(const GltfSpecularGlossiness& m);

} // namespace phongrast
