#version 300 es
// LDPRT fragment shader: the radiance interpolated from ldprt.vert.glsl, exposure and sRGB-like gamma.
precision highp float;
in vec3 vRadiance;
uniform float uExposure;
out vec4 fragColor;
void main() {
    vec3 c = max(vRadiance, 0.0) * exp2(uExposure);
    fragColor = vec4(pow(c / (1.0 + c), vec3(1.0 / 2.2)), 1.0);
}
