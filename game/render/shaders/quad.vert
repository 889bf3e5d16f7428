#version 330 core
layout(location = 0) in vec2 aCorner;  // unit quad corner, -1..1
layout(location = 1) in vec4 aRect;    // centre.xy, half.xy
layout(location = 2) in vec4 aColour;
layout(location = 3) in vec4 aStyle;   // shape, angle, flags, param
uniform vec2 uScale;                   // world (or pixel) units -> clip space
uniform vec2 uOffset;
out vec2 vLocal;
out vec4 vColour;
flat out vec4 vStyle;
void main() {
    float c = cos(aStyle.y), s = sin(aStyle.y);
    vec2 p = aCorner * aRect.zw;
    p = vec2(c * p.x - s * p.y, s * p.x + c * p.y);
    gl_Position = vec4((aRect.xy + p) * uScale + uOffset, 0.0, 1.0);
    vLocal = aCorner;
    vColour = aColour;
    vStyle = aStyle;
}
