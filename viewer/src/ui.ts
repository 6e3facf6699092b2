// The lighting UI and the other controls of the panel: menus, tone map and exposure, background and sun,
// shift/right-drag to rotate the light, drop a .hdr, the c key.
import { axisAngle, mat3Mul } from 'three-prt';
import * as THREE from 'three';
import { TONE_MAPS } from './output';
import { projectUpload } from './probeUpload';
import type { Viewer, ViewerEvents } from './viewer';
import type { Probe } from './data';

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;

export function showMessage(text: string, isError = true) {
  const el = $('message');
  el.textContent = text;
  el.className = isError ? 'error' : 'note';
  el.style.display = text ? 'block' : 'none';
  if (isError && text) console.warn(`prtkit viewer: ${text}`);
}

function fillSelect(id: string, items: [string, string][], value: string) {
  const sel = $<HTMLSelectElement>(id);
  sel.innerHTML = '';
  for (const [v, label] of items) {
    const o = document.createElement('option');
    o.value = v; o.textContent = label; sel.appendChild(o);
  }
  sel.value = value;
}

/** The page's side of the viewer's events; `exposure` is the ?exposure= value, if any. */
export function panelEvents(exposure: string | null, viewer: () => Viewer | undefined): ViewerEvents {
  let exposureSet = exposure !== null;
  return {
    message: showMessage,
    probesChanged: (probes: Probe[], selected: string) => fillSelect('probe', probes.map((p) => [p.id, p.label]), selected),
    selected: (kind, id) => {
      $<HTMLSelectElement>(kind).value = id;
      const v = viewer();
      if (kind === 'probe' && !exposureSet && v) {     // the first probe sets an exposure that fits it
        exposureSet = true;
        setExposure(Math.max(-8, Math.min(8, Math.round(10 * Math.log2(0.5 / v.meanRadiance)) / 10)));
      }
    },
    info: (text) => { $('info').textContent = text; },
  };
}

function setExposure(ev: number) {
  const slider = $<HTMLInputElement>('exposure');
  slider.value = String(ev);
  slider.dispatchEvent(new Event('input'));
}

function guard(p: Promise<unknown>) {
  p.catch((err) => showMessage(String((err as Error).message ?? err)));
}

/** Wire the panel, the light drag and the drop target to `v`. */
export function bindUi(v: Viewer, exposure: string | null) {
  const m = v.manifest;
  fillSelect('set', m.sets.map((s) => [s.id, s.label]), v.stats.set);
  $<HTMLSelectElement>('set').onchange = (e) => guard(v.setSet((e.target as HTMLSelectElement).value));
  $<HTMLSelectElement>('probe').onchange = (e) => guard(v.setProbe((e.target as HTMLSelectElement).value));
  $<HTMLSelectElement>('tonemap').onchange = (e) => {
    v.stage.renderer.toneMapping = TONE_MAPS[(e.target as HTMLSelectElement).value];
    (v.stage.output.material as THREE.Material).needsUpdate = true;
    v.requestRender();
  };
  $<HTMLInputElement>('exposure').oninput = (e) => {
    const ev = Number((e.target as HTMLInputElement).value);
    v.stage.outputUniforms.uExposure.value = Math.pow(2, ev);
    $('exposureValue').textContent = `${ev >= 0 ? '+' : ''}${ev.toFixed(1)} EV`;
    v.requestRender();
  };
  if (exposure !== null) setExposure(Number(exposure));
  else $<HTMLInputElement>('exposure').dispatchEvent(new Event('input'));
  $<HTMLInputElement>('background').onchange = (e) => v.setBackgroundVisible((e.target as HTMLInputElement).checked);
  const sunBox = $<HTMLInputElement>('sun'), sunSlider = $<HTMLInputElement>('sunIntensity');
  const sun = () => v.setSun(sunBox.checked, Number(sunSlider.value));
  sunBox.onchange = sun;
  sunSlider.oninput = sun;
  if (v.daylight) {                                 // the time-of-day slider (prtkit view --daylight)
    $('timeRow').style.display = '';
    const slider = $<HTMLInputElement>('time');
    slider.max = String(v.daylight.minutes);
    slider.oninput = () => {
      const minutes = Number(slider.value);
      v.setTimeOfDay(minutes);
      const st = v.daylightState!;
      const t = new Date(Date.parse(v.daylight!.def.start) + minutes * 60000);
      $('timeValue').textContent = `${t.toISOString().slice(11, 16)} UTC, sun ${st.elevation.toFixed(1)}\u00b0`;
    };
  }
  $<HTMLButtonElement>('resetLight').onclick = () => v.setLightRotation([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  window.addEventListener('keydown', (e) => {
    if (e.key !== 'c') return;                     // flip between the compressed set and its source
    const other = v.otherForm();
    if (other) guard(v.setSet(other));
  });
  bindLightDrag(v);
  bindDrop(v);
  window.addEventListener('resize', () => v.resize());
  v.resize();
}

/** Shift+drag or right-drag: yaw about world +Y, pitch about the camera's right axis (also the LDPRT page's). */
export function bindLightDrag(v: Pick<Viewer, 'stage' | 'lightRot' | 'setLightRotation'>) {
  const canvas = v.stage.renderer.domElement;
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());
  let last: [number, number] | null = null;
  canvas.addEventListener('pointerdown', (e) => {
    if (e.shiftKey || e.button === 2) {
      last = [e.clientX, e.clientY];
      v.stage.controls.enabled = false;
      canvas.setPointerCapture(e.pointerId);
    }
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!last) return;
    const dx = e.clientX - last[0], dy = e.clientY - last[1];
    last = [e.clientX, e.clientY];
    const right = new THREE.Vector3().setFromMatrixColumn(v.stage.camera.matrixWorld, 0).normalize();
    const yaw = axisAngle(0, 1, 0, dx * 0.01);
    const pitch = axisAngle(right.x, right.y, right.z, dy * 0.01);
    v.setLightRotation(mat3Mul(yaw, mat3Mul(pitch, v.lightRot)));
  });
  const end = () => { last = null; v.stage.controls.enabled = true; };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
}

/** Drop a .hdr anywhere on the page to light with it. */
function bindDrop(v: Viewer) {
  window.addEventListener('dragover', (e) => { e.preventDefault(); });
  window.addEventListener('drop', (e) => {
    e.preventDefault();
    const f = e.dataTransfer?.files?.[0];
    if (!f) return;
    guard((async () => {
      const bytes = new Uint8Array(await f.arrayBuffer());
      showMessage(`projecting ${f.name} ...`, false);
      const up = await projectUpload(f.name, bytes, v.manifest.order, v.manifest.server?.probeApi ?? null,
                                     v.manifest.window);
      await v.addProbe(up.probe, up.image);
      showMessage('');
    })());
  });
}
