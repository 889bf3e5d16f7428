#version 330 core
layout(location = 0) in vec2 aPos;
layout(location = 1) in vec4 aColour;
uniform vec2 uScale;
uniform vec2 uOffset;
out vec4 vColour;
void main() {
    gl_Position = vec4(aPos * uScale + uOffset, 0.0, 1.0);
    vColour = aColour;
}
