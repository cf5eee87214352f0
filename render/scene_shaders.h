#pragma once
// GLSL 3.30 sources of the scene renderer. Colours arrive in sRGB and are lit in linear
// space; every program writes sRGB. Internal to pronk_render.

namespace pronk::render::shaders {

// Shared lighting: a sun (direction uSunDir, towards the sun) with a soft shadow from a
// depth map, plus sky light from above and a warm bounce from the ground below. Written
// for llvmpipe, where every instruction runs for a million pixels: gamma 2 instead of
// 2.2 (a square and a square root instead of pow), powers by repeated squaring, and four
// shadow taps that each filter 2x2 texels in the sampler. The map covers just the
// casters' footprint, so most of the ground skips the taps.
#define PRONK_LIGHTING_GLSL                                                                 \
  "uniform vec3 uSunDir;\n"                                                                 \
  "uniform sampler2DShadow uShadowMap;\n"                                                   \
  "uniform int uShadows;\n"                                                                 \
  "uniform float uShadowTexel;\n"                                                           \
  "vec3 toLinear(vec3 c) { return c * c; }\n"                                               \
  "vec3 toSrgb(vec3 c) { return sqrt(clamp(c, 0.0, 1.0)); }\n"                              \
  "uniform vec3 kSun, kSky, kBounce;\n"                                                     \
  "float sunShadow(vec4 lightClip, float ndl) {\n"                                          \
  "  if (uShadows == 0) return 1.0;\n"                                                      \
  "  vec3 p = lightClip.xyz * 0.5 + 0.5;\n"                                                 \
  "  if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0 || p.z >= 1.0) return 1.0;\n" \
  "  float bias = uShadowTexel * (1.0 + 2.0 * sqrt(1.0 - ndl * ndl));\n"                    \
  "  float r = 1.6 * uShadowTexel, z = p.z - bias;\n"                                       \
  "  float sum = textureLod(uShadowMap, vec3(p.xy + vec2(-0.38, -0.92) * r, z), 0.0)\n"     \
  "            + textureLod(uShadowMap, vec3(p.xy + vec2(0.92, -0.38) * r, z), 0.0)\n"      \
  "            + textureLod(uShadowMap, vec3(p.xy + vec2(0.38, 0.92) * r, z), 0.0)\n"       \
  "            + textureLod(uShadowMap, vec3(p.xy + vec2(-0.92, 0.38) * r, z), 0.0);\n"     \
  "  return 0.25 * sum;\n"                                                                  \
  "}\n"                                                                                     \
  "float pow32(float x) { x *= x; x *= x; x *= x; x *= x; return x * x; }\n"               \
  "vec3 shade(vec3 albedoSrgb, vec3 n, vec3 viewDir, vec4 lightClip, float gloss) {\n"      \
  "  vec3 albedo = toLinear(albedoSrgb);\n"                                                 \
  "  float ndl = max(dot(n, uSunDir), 0.0);\n"                                              \
  "  float shadow = ndl > 0.0 ? sunShadow(lightClip, ndl) : 0.0;\n"                         \
  "  vec3 ambient = mix(kBounce, kSky, 0.5 + 0.5 * n.z);\n"                                 \
  "  vec3 h = normalize(uSunDir + viewDir);\n"                                              \
  "  float spec = gloss * pow32(max(dot(n, h), 0.0)) * ndl;\n"                              \
  "  float f = 1.0 - max(dot(n, viewDir), 0.0);\n"                                          \
  "  float rim = f * f * f * 0.12;\n"                                                       \
  "  return albedo * (ambient + kSun * ndl * shadow) + kSun * spec * shadow + kSky * rim;\n" \
  "}\n"

// The scene batch, already in world space: colour (sRGB) and gloss per vertex.
inline const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColorGloss;
uniform mat4 uViewProj;
uniform mat4 uLightViewProj;
uniform float uNormalOffset;  // metres: shadow lookups start off the surface (no acne)
out vec3 vWorld;
out vec3 vNormal;
out vec4 vColorGloss;
out vec4 vLightClip;
void main() {
  vWorld = aPosition;
  vNormal = aNormal;
  vColorGloss = aColorGloss;
  vLightClip = uLightViewProj * vec4(aPosition + aNormal * uNormalOffset, 1.0);
  gl_Position = uViewProj * vec4(aPosition, 1.0);
}
)";

inline const char* kMeshFragment = "#version 330 core\n" PRONK_LIGHTING_GLSL R"(
uniform vec3 uEye;
in vec3 vWorld;
in vec3 vNormal;
in vec4 vColorGloss;
in vec4 vLightClip;
out vec4 fragColor;
void main() {
  vec3 n = normalize(vNormal);
  vec3 v = normalize(uEye - vWorld);
  fragColor = vec4(toSrgb(shade(vColorGloss.rgb, n, v, vLightClip, vColorGloss.a)), 1.0);
}
)";

inline const char* kDepthVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
uniform mat4 uLightViewProj;
void main() { gl_Position = uLightViewProj * vec4(aPosition, 1.0); }
)";

inline const char* kDepthFragment = R"(#version 330 core
void main() {}
)";

// The ground, z = 0: box-filtered checker tiles, lines every metre, fog into the sky's
// horizon colour with distance. The lit and shadowed tile colours are worked out once per
// frame on the CPU (lit_ground()). llvmpipe runs both sides of a branch, so the shadow
// lookups live in a second program used only on the patch of ground the shadow map covers;
// the rest of the ground never pays for them.
inline const char* kGroundVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
uniform mat4 uModel;
uniform mat4 uViewProj;
uniform mat4 uLightViewProj;
uniform vec4 uDepthPlane;  // distance in front of the eye = dot(uDepthPlane, (world, 1))
out vec3 vWorld;
out vec4 vLightClip;
out float vDepth;
void main() {
  vec4 world = uModel * vec4(aPosition, 1.0);
  vWorld = world.xyz;
  vLightClip = uLightViewProj * world;
  vDepth = dot(uDepthPlane, world);
  gl_Position = uViewProj * world;
}
)";

inline const char* kGroundBody = R"(
uniform float uTile;
uniform vec3 uHorizon;
uniform vec3 uLightTile, uDarkTile, uLine;  // sRGB, in full sun
uniform vec3 uShade;                        // sRGB factor of a fully shadowed pixel
in vec3 vWorld;
in vec4 vLightClip;
in float vDepth;
out vec4 fragColor;
void main() {
  vec2 fw = max(fwidth(vWorld.xy), vec2(1e-4));
  vec2 inv = 1.0 / fw;
  // The fraction of the pixel's footprint (1.2 pixels wide) that lies on dark tiles: the
  // integral of the checker over the footprint, so far tiles blend instead of flickering.
  vec2 p = vWorld.xy * (0.5 / uTile), hw = fw * (0.3 / uTile);
  vec2 i = (abs(fract(p - hw) - 0.5) - abs(fract(p + hw) - 0.5)) * inv * (uTile / 0.6);
  float dark = 0.5 - 0.5 * i.x * i.y;
  // Thin lines every metre help judge distance and speed; they fade before they alias.
  vec2 m = abs(fract(vWorld.xy + 0.5) - 0.5) * inv;
  float line = (1.0 - clamp(min(m.x, m.y) - 0.5, 0.0, 1.0)) * clamp(1.0 - (fw.x + fw.y) * 12.0, 0.0, 1.0);
  vec3 c = mix(mix(uLightTile, uDarkTile, dark), uLine, 0.6 * line);
  c *= GROUND_SHADOW;
  float f = clamp((vDepth - 8.0) * (1.0 / 130.0), 0.0, 1.0);
  fragColor = vec4(mix(c, uHorizon, f * (2.0 - f)), 1.0);
}
)";

// kGroundBody's GROUND_SHADOW: no shadow, or the sun's shadow on a horizontal surface.
inline const char* kGroundHeader = "#version 330 core\n#define GROUND_SHADOW 1.0\n";
inline const char* kShadowedGroundHeader =
    "#version 330 core\n#define GROUND_SHADOW mix(uShade, vec3(1.0), sunShadow(vLightClip, uSunDir.z))\n"
    PRONK_LIGHTING_GLSL;

// The sky: a dome around the eye whose vertices carry the gradient's colour (in the
// normal slot), drawn last so only uncovered pixels run its one-line fragment shader.
inline const char* kSkyVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColor;
uniform mat4 uModel;
uniform mat4 uViewProj;
out vec3 vColor;
void main() {
  vColor = aColor;
  gl_Position = uViewProj * uModel * vec4(aPosition, 1.0);
}
)";

inline const char* kSkyFragment = R"(#version 330 core
in vec3 vColor;
out vec4 fragColor;
void main() { fragColor = vec4(vColor, 1.0); }
)";

}  // namespace pronk::render::shaders
