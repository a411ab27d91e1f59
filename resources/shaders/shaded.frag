#version 330 core
in vec3 vNormal;
in vec3 vViewPos;
uniform vec3 uColor;
out vec4 fragColor;
// Two-sided Blinn-Phong with a key and a fill light fixed to the camera.
void main() {
  vec3 n = normalize(vNormal);
  vec3 v = normalize(-vViewPos);
  if (dot(n, v) < 0.0) n = -n;
  vec3 key = normalize(vec3(0.4, 0.6, 1.0));
  vec3 fill = normalize(vec3(-0.6, -0.2, 0.5));
  float diff = max(dot(n, key), 0.0) * 0.75 + max(dot(n, fill), 0.0) * 0.25;
  float spec = pow(max(dot(n, normalize(key + v)), 0.0), 40.0) * 0.15;
  fragColor = vec4(uColor * (0.18 + diff) + vec3(spec), 1.0);
}
