#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in float aScalar;
uniform mat4 uView;
uniform mat4 uProjection;
out vec3 vNormal;
out vec3 vViewPos;
out float vScalar;
void main() {
  vec4 p = uView * vec4(aPosition, 1.0);
  vViewPos = p.xyz;
  vNormal = mat3(uView) * aNormal;
  vScalar = aScalar;
  gl_Position = uProjection * p;
}
