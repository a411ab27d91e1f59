#version 330 core
in vec3 vNormal;
in vec3 vViewPos;
in float vScalar;
uniform vec3 uColor;
uniform float uAlpha;
uniform bool uUseScalar;
uniform vec2 uRange;
out vec4 fragColor;

// A perceptually ordered blue-green-yellow ramp (close to viridis), for residuals, weights, errors.
vec3 ramp(float t) {
  t = clamp(t, 0.0, 1.0);
  vec3 c0 = vec3(0.267, 0.005, 0.329), c1 = vec3(0.128, 0.567, 0.551), c2 = vec3(0.993, 0.906, 0.144);
  return t < 0.5 ? mix(c0, c1, t * 2.0) : mix(c1, c2, t * 2.0 - 1.0);
}

// Two-sided Blinn-Phong with a key and a fill light fixed to the camera.
void main() {
  vec3 n = normalize(vNormal);
  vec3 v = normalize(-vViewPos);
  if (dot(n, v) < 0.0) n = -n;
  vec3 key = normalize(vec3(0.4, 0.6, 1.0));
  vec3 fill = normalize(vec3(-0.6, -0.2, 0.5));
  float diff = max(dot(n, key), 0.0) * 0.75 + max(dot(n, fill), 0.0) * 0.25;
  float spec = pow(max(dot(n, normalize(key + v)), 0.0), 40.0) * 0.15;
  // A vertex without a value (the sentinel below -1e29) keeps the base colour.
  vec3 base = uUseScalar && vScalar > -1e29 ? ramp((vScalar - uRange.x) / max(uRange.y - uRange.x, 1e-20)) : uColor;
  fragColor = vec4(base * (0.18 + diff) + vec3(spec), uAlpha);
}
