#version 330 core
// Clear water (tears): little body colour, a Schlick Fresnel reflection of a soft studio environment
// (bright above, dark below, in view space so it turns with the camera like a real reflection), and a
// sharp specular highlight from the key and fill lights. Written premultiplied (blend ONE,
// ONE_MINUS_SRC_ALPHA): the reflection and highlight add light, the body covers what lies behind.
in vec3 vNormal;
in vec3 vViewPos;
in float vScalar;
uniform vec3 uColor;       // base colour (linear)
uniform float uOpacity;    // 1 - transmission, times the base colour's alpha
uniform float uIor;        // index of refraction: the Fresnel reflectance at normal incidence
uniform float uBackFace;   // 1 for the pass over the far side of the body
out vec4 fragColor;

vec3 environment(vec3 r) {
  float up = clamp(r.y * 0.5 + 0.5, 0.0, 1.0);
  vec3 sky = mix(vec3(0.10, 0.11, 0.13), vec3(0.75, 0.78, 0.82), smoothstep(0.45, 0.95, up));
  // A window-like softbox above and to the side: the bright streak real tears show.
  float box = smoothstep(0.93, 0.985, dot(r, normalize(vec3(0.45, 0.75, 0.5))));
  return sky + vec3(1.2) * box;
}

void main() {
  vec3 n = normalize(vNormal);
  vec3 v = normalize(-vViewPos);
  if (dot(n, v) < 0.0) n = -n;
  float f0 = pow((uIor - 1.0) / (uIor + 1.0), 2.0);
  float cosv = clamp(dot(n, v), 0.0, 1.0);
  float fresnel = f0 + (1.0 - f0) * pow(1.0 - cosv, 5.0);
  vec3 key = normalize(vec3(0.4, 0.6, 1.0));
  vec3 fill = normalize(vec3(-0.6, -0.2, 0.5));
  float spec = pow(max(dot(n, normalize(key + v)), 0.0), 400.0) * 2.0 + pow(max(dot(n, normalize(fill + v)), 0.0), 160.0) * 0.5;
  vec3 reflected = environment(reflect(-v, n)) * fresnel;
  float body = mix(0.06, 0.9, clamp(uOpacity, 0.0, 1.0));
  float diff = max(dot(n, key), 0.0) * 0.6 + 0.4;
  float side = uBackFace > 0.5 ? 0.5 : 1.0;  // the far side is seen through the near one
  vec3 colour = (uColor * diff * body + reflected + vec3(spec)) * side;
  float alpha = clamp((body + fresnel * (1.0 - body)) * side, 0.0, 1.0);
  fragColor = vec4(colour, alpha);
}
