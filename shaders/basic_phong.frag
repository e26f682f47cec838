// BasicPhong: the reference shader of the article's table (3 textures: diffuse, specular, normal).
// It reads its two parameters from the same flat varyings as the deposit shader.
#include "common.glsl"
#include "varyings.glsl"
#include "lighting.glsl"

layout(binding = 0) uniform sampler2D DiffuseMap;
layout(binding = 1) uniform sampler2D SpecularMap;
layout(binding = 2) uniform sampler2D NormalMap;

layout(location = 0) out vec4 outColor;

void main() {
    loadInstanceParams();
    mat3 TBN = tangentFrame(v.normal, v.tangent);
    vec3 diffuse = texture(DiffuseMap, v.uv).rgb;
    vec3 N = normalize(TBN * unpackNormal(texture(NormalMap, v.uv).rgb));
    float specular = P.specularStrength * texture(SpecularMap, v.uv).r;
    vec3 V = normalize(frame.cameraPos.xyz - v.worldPos);
    vec3 color = phongLighting(N, V, diffuse, diffuse * specular, P.glossiness, sunShadow(v.worldPos, v.normal));
    if (frame.options.x == 4) color = instanceColor(v.instance);
    outColor = vec4(color, 1.0);
}
