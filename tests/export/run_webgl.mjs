// Run the exported GLSL decoding shader in headless Chromium (WebGL2 on SwiftShader) and read back its output.
// usage: node run_webgl.mjs spec.json out.json
// spec: {vert, frag: GLSL sources; n: vertices; attributes: {NAME: {b64, type: "FLOAT"|"SHORT"|"UNSIGNED_SHORT",
//        size, normalized, integer (vertexAttribIPointer)}}; constants: {b64 (RGBA float32 texels), width, height}
//        bound as uConst on unit 0; textures (optional): {NAME: {b64, width, height, format: "RGBA"|"RGB",
//        filter (optional): "LINEAR" (needs OES_texture_float_linear; NEAREST otherwise), wrapS: "REPEAT" (else clamp)}}
//        on units 1, 2, ...; uniforms: {NAME: number (uniform1f) or {fn: "uniform3fv"|"uniformMatrix4fv"|...,
//        value}}; width; feedbackOnly (optional: skip the rendering pass, for shaders that place vertices)}
// out:  {feedback: b64 float32 (n, 3) of vRadiance by transform feedback, pixels: b64 float32 (H, W, 4) of
//        the fragment shader's output in an RGBA32F target (one point per vertex, row 0 at the bottom),
//        width, height, renderer} or {error}
import { createRequire } from 'node:module';
import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { openPage } from '../viewer/chromium.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const require = createRequire(resolve(here, '../../viewer/package.json'));
const { chromium } = require('playwright-core');

const spec = JSON.parse(readFileSync(process.argv[2], 'utf8'));
let out;
let close = async () => {};
try {
  const opened = await openPage(chromium, undefined);
  close = opened.close;
  const page = opened.page;
  await page.setContent('<!doctype html><html><body></body></html>');
  out = await page.evaluate((spec) => {
    const unb64 = (s) => { const b = atob(s); const u = new Uint8Array(b.length);
      for (let i = 0; i < b.length; i++) u[i] = b.charCodeAt(i); return u.buffer; };
    const b64 = (buf) => { const u = new Uint8Array(buf); let s = '';
      for (let i = 0; i < u.length; i += 0x8000) s += String.fromCharCode(...u.subarray(i, i + 0x8000));
      return btoa(s); };
    const W = spec.width, H = Math.ceil(spec.n / W);
    const canvas = document.createElement('canvas');
    const gl = canvas.getContext('webgl2');
    if (!gl) return { error: 'no WebGL2 context' };
    if (!gl.getExtension('EXT_color_buffer_float')) return { error: 'no EXT_color_buffer_float' };
    const shader = (type, src) => {
      const s = gl.createShader(type); gl.shaderSource(s, src); gl.compileShader(s);
      if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error('compile: ' + gl.getShaderInfoLog(s));
      return s;
    };
    try {
      const prog = gl.createProgram();
      gl.attachShader(prog, shader(gl.VERTEX_SHADER, spec.vert));
      gl.attachShader(prog, shader(gl.FRAGMENT_SHADER, spec.frag));
      gl.transformFeedbackVaryings(prog, ['vRadiance'], gl.SEPARATE_ATTRIBS);
      gl.linkProgram(prog);
      if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) throw new Error('link: ' + gl.getProgramInfoLog(prog));
      gl.useProgram(prog);
      const vao = gl.createVertexArray(); gl.bindVertexArray(vao);
      const bind = (name, data, type, size, normalized, integer) => {
        const loc = gl.getAttribLocation(prog, name);
        if (loc < 0) throw new Error(`attribute ${name} is not active in the shader`);
        const buf = gl.createBuffer(); gl.bindBuffer(gl.ARRAY_BUFFER, buf);
        gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
        gl.enableVertexAttribArray(loc);
        if (integer) gl.vertexAttribIPointer(loc, size, gl[type], 0, 0);
        else gl.vertexAttribPointer(loc, size, gl[type], normalized, 0, 0);
      };
      for (const [name, a] of Object.entries(spec.attributes))
        bind(name, unb64(a.b64), a.type, a.size, a.normalized, a.integer);
      const texture = (unit, t, name) => {
        const tex = gl.createTexture(); gl.activeTexture(gl.TEXTURE0 + unit); gl.bindTexture(gl.TEXTURE_2D, tex);
        const linear = t.filter === 'LINEAR';
        if (linear && !gl.getExtension('OES_texture_float_linear')) throw new Error('no OES_texture_float_linear');
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, linear ? gl.LINEAR : gl.NEAREST);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, linear ? gl.LINEAR : gl.NEAREST);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, t.wrapS === 'REPEAT' ? gl.REPEAT : gl.CLAMP_TO_EDGE);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
        const rgb = t.format === 'RGB';
        gl.texImage2D(gl.TEXTURE_2D, 0, rgb ? gl.RGB32F : gl.RGBA32F, t.width, t.height, 0, rgb ? gl.RGB : gl.RGBA,
                      gl.FLOAT, new Float32Array(unb64(t.b64)));
        gl.uniform1i(gl.getUniformLocation(prog, name), unit);
      };
      if (spec.constants) texture(0, spec.constants, 'uConst');
      Object.entries(spec.textures ?? {}).forEach(([name, t], i) => texture(1 + i, t, name));
      const eye = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
      gl.uniformMatrix4fv(gl.getUniformLocation(prog, 'modelViewMatrix'), false, eye);
      gl.uniformMatrix4fv(gl.getUniformLocation(prog, 'projectionMatrix'), false, eye);
      for (const [name, u] of Object.entries(spec.uniforms)) {
        const loc = gl.getUniformLocation(prog, name);
        if (typeof u === 'number') gl.uniform1f(loc, u);
        else if (u.fn.startsWith('uniformMatrix')) gl[u.fn](loc, false, new Float32Array(u.value));
        else gl[u.fn](loc, new Float32Array(u.value));
      }

      // 1. Transform feedback: vRadiance of every vertex exactly as the vertex shader wrote it.
      const tfBuf = gl.createBuffer(); gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, tfBuf);
      gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, spec.n * 12, gl.STATIC_READ);
      const tf = gl.createTransformFeedback(); gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, tf);
      gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, tfBuf);
      gl.enable(gl.RASTERIZER_DISCARD);
      gl.beginTransformFeedback(gl.POINTS); gl.drawArrays(gl.POINTS, 0, spec.n); gl.endTransformFeedback();
      gl.disable(gl.RASTERIZER_DISCARD);
      gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
      const feedback = new Float32Array(spec.n * 3);
      gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, tfBuf);
      gl.getBufferSubData(gl.TRANSFORM_FEEDBACK_BUFFER, 0, feedback);
      gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, null);

      if (spec.feedbackOnly) return { feedback: b64(feedback.buffer), renderer: gl.getParameter(gl.RENDERER) };

      // 2. Rendered: vertex i as a point at the centre of pixel (i % W, i / W) (POSITION is replaced by those
      //    clip coordinates; the matrices are identities), through the fragment shader into RGBA32F.
      const clip = new Float32Array(spec.n * 3);
      for (let i = 0; i < spec.n; i++) {
        clip[3 * i] = ((i % W) + 0.5) / W * 2 - 1; clip[3 * i + 1] = (Math.floor(i / W) + 0.5) / H * 2 - 1;
      }
      bind('POSITION', clip, 'FLOAT', 3, false);
      const fbo = gl.createFramebuffer(); gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
      const rb = gl.createRenderbuffer(); gl.bindRenderbuffer(gl.RENDERBUFFER, rb);
      gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA32F, W, H);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb);
      if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) throw new Error('RGBA32F target incomplete');
      gl.viewport(0, 0, W, H); gl.clearColor(0, 0, 0, 0); gl.clear(gl.COLOR_BUFFER_BIT);
      gl.drawArrays(gl.POINTS, 0, spec.n);
      const pixels = new Float32Array(W * H * 4);
      gl.readPixels(0, 0, W, H, gl.RGBA, gl.FLOAT, pixels);
      const err = gl.getError();
      if (err !== gl.NO_ERROR) throw new Error('GL error ' + err);
      return { feedback: b64(feedback.buffer), pixels: b64(pixels.buffer), width: W, height: H,
               renderer: gl.getParameter(gl.RENDERER) };
    } catch (e) {
      return { error: String(e.message ?? e) };
    }
  }, spec);
} catch (e) {
  out = { error: String(e.message ?? e) };
} finally {
  await close();
}
writeFileSync(process.argv[3], JSON.stringify(out));
