// common/render/shading.h's shade_local, mirrored in GLSL (a shared convention, like the camera):
//   color = ao * (ambient*albedo + sum_l I_l*(diffuse*albedo*max(0, n.l)
//                                             + specular*max(0, n.h)^shininess))
// n unit normal facing the viewer, l unit direction to the light, v unit direction to
// the eye, h = normalize(l + v); lights with n.l <= 0 contribute nothing.
struct Light {
  vec4 direction;  // xyz unit, world, towards the light
  vec4 radiance;   // rgb color * intensity
};
layout(std430, binding = 2) readonly buffer Lights { Light lights[]; };

// material: ambient, diffuse, specular, shininess
vec3 shade_local(vec3 albedo, vec3 n, vec3 v, int light_count, vec4 material, float ao) {
  vec3 c = material.x * albedo;
  for (int i = 0; i < light_count; ++i) {
    vec3 l = lights[i].direction.xyz;
    float ndl = dot(n, l);
    if (ndl <= 0.0) continue;
    vec3 h = l + v;
    float hl = length(h);
    float spec = 0.0;
    if (hl > 0.0) {
      float ndh = max(0.0, dot(n, h) / hl);
      spec = material.z * (material.w == 0.0 ? 1.0 : pow(ndh, material.w));
    }
    c += lights[i].radiance.rgb * (material.y * albedo * ndl + spec);
  }
  return ao * c;
}
