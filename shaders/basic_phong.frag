// BasicPhong: the reference shader of the article's table (3 textures: diffuse, specular, normal).
#include "common.glsl"
#include "lighting.glsl"

layout(binding = 0) uniform sampler2D DiffuseMap;
layout(binding = 1) uniform sampler2D SpecularMap;
layout(binding = 2) uniform sampler2D NormalMap;

in VsOut {
    vec3 worldPos;
    vec3 normal;
    vec4 tangent;
    vec2 uv;
    flat int instance;
} vi;

layout(location = 0) out vec4 outColor;

void main() {
    InstanceData I = instances[vi.instance];
    mat3 TBN = tangentFrame(vi.normal, vi.tangent);
    vec3 diffuse = texture(DiffuseMap, vi.uv).rgb;
    vec3 N = normalize(TBN * unpackNormal(texture(NormalMap, vi.uv).rgb));
    float specular = I.rimLight.w * texture(SpecularMap, vi.uv).r;
    vec3 V = normalize(frame.cameraPos.xyz - vi.worldPos);
    outColor = vec4(phongLighting(N, V, diffuse, diffuse * specular, I.gloss.x, sunShadow(vi.worldPos, vi.normal)), 1.0);
}
