#version 300 es
// prtkit: linear exit radiance out; tone map in a later pass (the viewer does exposure + three.js tone mapping).
precision highp float;
in vec3 vRadiance;
out vec4 fragColor;
void main() { fragColor = vec4(vRadiance, 1.0); }
