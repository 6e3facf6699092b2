// The page of the LDPRT viewer: its panel (evaluation, lighting, exposure, animation, play/pause, time scrub,
// light spin), the shift/right-drag that turns the light, and window.prtViewer for tests and benchmarks.
import { type LDPRTEvaluation, type LDPRTFilter } from 'three-prt';
import { LDPRTViewer, type LDPRTManifest } from './ldprtViewer';
import { bindLightDrag } from './ui';

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;

const PANEL = `
  <label>evaluation <select id="ldprtEval">
    <option value="full">full (SH in each lobe axis)</option><option value="latlong">table 64x32 lat-long</option>
    <option value="cube">table 16x16 cube</option></select></label>
  <label>table lookup <select id="ldprtFilter">
    <option value="auto">auto</option><option value="hardware">texture unit (float linear)</option>
    <option value="manual">4 texelFetch + mix</option></select></label>
  <label>lighting <select id="probe"></select></label>
  <label>exposure <input id="exposure" type="range" min="-8" max="8" step="0.1" value="0"><span id="exposureValue"></span></label>
  <label>animation <select id="ldprtAnim"></select></label>
  <label><button id="ldprtPlay">play</button> <input id="ldprtTime" type="range" min="0" max="1" step="0.001" value="0"></label>
  <label>rotate the light <input id="ldprtSpin" type="checkbox"></label>
  <label>probe as background <input id="background" type="checkbox" checked></label>
  <button id="resetLight">reset light rotation</button>
  <div class="hint">LDPRT: skinning and lobes on the GPU · drag: orbit · shift+drag or right-drag: rotate the light</div>`;

function options(sel: HTMLSelectElement, items: [string, string][], value: string) {
  sel.innerHTML = '';
  for (const [v, label] of items) {
    const o = document.createElement('option');
    o.value = v; o.textContent = label; sel.appendChild(o);
  }
  sel.value = value;
}

/** Whether the manifest at `url` is an LDPRT payload (prtkit.viewer.payload_ldprt). */
export async function isLDPRTManifest(url: string): Promise<boolean> {
  try {
    const r = await fetch(new URL(url, location.href));
    return r.ok && ((await r.json()) as { format?: string }).format === 'prtkit.view.ldprt';
  } catch {
    return false;
  }
}

/** Start the LDPRT viewer on the page (main.ts dispatches here for an LDPRT manifest). */
export async function startLDPRT(params: URLSearchParams, manifestUrl: string,
                                 showMessage: (text: string) => void): Promise<void> {
  $('panel').innerHTML = PANEL;
  const v = new LDPRTViewer($<HTMLCanvasElement>('view'), new URL('.', location.href), params.get('msaa'), {
    info: (text) => { $('info').textContent = text; },
    changed: () => sync(v),
  });
  const api = { ready: false, errors: [] as string[], viewer: v };
  (window as unknown as { prtViewer: typeof api }).prtViewer = api;
  await loadOrReport(api, showMessage, async () => {
    await v.load(manifestUrl, { probe: params.get('probe'), evaluation: params.get('evaluation'),
                                animation: params.get('animation') });
    const filter = params.get('filter');
    if (filter) v.setFilter(filter as LDPRTFilter);
    bind(v, params.get('exposure'));
  });
}

/** Run `load`; then the page is ready, or its error is shown and kept in `api.errors` (for tests). */
export async function loadOrReport(api: { ready: boolean; errors: string[] }, showMessage: (text: string) => void,
                                   load: () => Promise<void>): Promise<void> {
  try {
    await load();
    api.ready = true;
  } catch (err) {
    const msg = `could not load the data: ${(err as Error).message}`;
    api.errors.push(msg);
    showMessage(msg);
    console.error(msg);
  }
}

function sync(v: LDPRTViewer) {
  if (!v.manifest || !$('ldprtEval')) return;
  $<HTMLSelectElement>('ldprtEval').value = v.evaluation;
  $<HTMLSelectElement>('ldprtFilter').value = v.material.filter;
  $<HTMLButtonElement>('ldprtPlay').textContent = v.playing ? 'pause' : 'play';
  $<HTMLInputElement>('ldprtSpin').checked = v.spinning;
  const t = $<HTMLInputElement>('ldprtTime');
  t.max = String(v.duration || 1);
  t.value = String(v.time);
}

function bind(v: LDPRTViewer, exposure: string | null) {
  const m: LDPRTManifest = v.manifest;
  options($('ldprtAnim'), [['', 'rest pose'], ...m.animations.map((a): [string, string] => [a.name, `${a.name} (${a.duration.toFixed(2)} s)`])],
          v.animation ?? '');
  $<HTMLSelectElement>('ldprtEval').onchange = (e) => v.setEvaluation((e.target as HTMLSelectElement).value as LDPRTEvaluation);
  $<HTMLSelectElement>('ldprtFilter').onchange = (e) => v.setFilter((e.target as HTMLSelectElement).value as LDPRTFilter);
  $<HTMLSelectElement>('ldprtAnim').onchange = (e) => v.setAnimation((e.target as HTMLSelectElement).value || null);
  $<HTMLButtonElement>('ldprtPlay').onclick = () => v.play(!v.playing);
  $<HTMLInputElement>('ldprtTime').oninput = (e) => { v.play(false); v.setTime(Number((e.target as HTMLInputElement).value)); };
  $<HTMLInputElement>('ldprtSpin').onchange = (e) => v.spin((e.target as HTMLInputElement).checked);
  bindLightPanel(v, exposure);
  sync(v);
}

/** The panel's lighting controls (#probe, #background, #resetLight, #exposure), the light drag and resizing. */
export function bindLightPanel(v: LDPRTViewer, exposure: string | null) {
  options($('probe'), v.manifest.probes.map((p) => [p.id, p.label]), v.probe.id);
  $<HTMLSelectElement>('probe').onchange = (e) => { v.setProbe((e.target as HTMLSelectElement).value).catch(console.error); };
  $<HTMLInputElement>('background').onchange = (e) => {
    v.bgMesh.visible = (e.target as HTMLInputElement).checked && !!v.probe.background;
    v.requestRender();
  };
  $<HTMLButtonElement>('resetLight').onclick = () => v.setLightRotation([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  const slider = $<HTMLInputElement>('exposure');
  slider.oninput = () => {
    const ev = Number(slider.value);
    v.stage.outputUniforms.uExposure.value = Math.pow(2, ev);
    $('exposureValue').textContent = `${ev >= 0 ? '+' : ''}${ev.toFixed(1)} EV`;
    v.requestRender();
  };
  slider.value = String(exposure !== null ? Number(exposure)
    : Math.max(-8, Math.min(8, Math.round(10 * Math.log2(0.5 / v.meanRadiance)) / 10)));
  slider.dispatchEvent(new Event('input'));
  bindLightDrag(v);
  window.addEventListener('resize', () => v.resize());
  v.resize();
}
