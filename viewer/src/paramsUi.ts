// The page of the parameterised-model viewer (prtkit view X.prtp): the slider (thickness scale, or amplitude
// with play/pause of its time curve), lighting, exposure, light spin, and window.prtViewer for tests.
import { ParamsViewer } from './paramsViewer';
import { bindLightPanel, loadOrReport } from './ldprtUi';

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;

/** Whether the manifest at `url` is a parameterised-model payload (prtkit.viewer.payload_params). */
export async function isParamsManifest(url: string): Promise<boolean> {
  try {
    const r = await fetch(new URL(url, location.href));
    return r.ok && ((await r.json()) as { format?: string }).format === 'prtkit.view.params';
  } catch {
    return false;
  }
}

function panel(model: string, compress: boolean): string {
  const drive = compress
    ? `<label>amplitude from <select id="paramsDrive"><option value="slider">the slider</option><option value="compression">skin compression (brow raised)</option></select></label>`
    : '';
  const slider = model === 'translucency'
    ? `<label>thickness scale <input id="paramsValue" type="range" min="-1" max="1" step="0.01" value="0"><span id="paramsLabel"></span></label>`
    : `<label>amplitude <input id="paramsValue" type="range" min="0" max="1" step="0.001" value="1"><span id="paramsLabel"></span></label>
  ${drive}
  <label><button id="paramsPlay">play</button> deepen and relax</label>`;
  return `${slider}
  <label>lighting <select id="probe"></select></label>
  <label>exposure <input id="exposure" type="range" min="-8" max="8" step="0.1" value="0"><span id="exposureValue"></span></label>
  <label>rotate the light <input id="paramsSpin" type="checkbox"></label>
  <label>probe as background <input id="background" type="checkbox" checked></label>
  <button id="resetLight">reset light rotation</button>
  <div class="hint">${model}: lobes made from the parameter per vertex, LDPRT shading on the GPU · drag: orbit · shift+drag or right-drag: rotate the light</div>`;
}

/** Start the parameterised-model viewer on the page (main.ts dispatches here for its manifest). */
export async function startParams(params: URLSearchParams, manifestUrl: string,
                                  showMessage: (text: string) => void): Promise<void> {
  const v: ParamsViewer = new ParamsViewer($<HTMLCanvasElement>('view'), new URL('.', location.href), params.get('msaa'), {
    info: (text) => { $('info').textContent = text; },
    changed: () => sync(v),
  });
  const api = { ready: false, errors: [] as string[], viewer: v };
  (window as unknown as { prtViewer: typeof api }).prtViewer = api;
  await loadOrReport(api, showMessage, async () => {
    const m = await (await fetch(new URL(manifestUrl, location.href))).json() as { model: string; params: { deform?: unknown } };
    $('panel').innerHTML = panel(m.model, !!m.params.deform);
    await v.load(manifestUrl, { probe: params.get('probe'), value: params.get('value'), drive: params.get('drive') });
    bind(v, params.get('exposure'));
  });
}

/** Slider position <-> value: log10 of the thickness scale, or the amplitude. */
function toSlider(v: ParamsViewer, x: number): number { return v.params.model === 'translucency' ? Math.log10(x) : x; }
function fromSlider(v: ParamsViewer, s: number): number { return v.params.model === 'translucency' ? Math.pow(10, s) : s; }

function sync(v: ParamsViewer) {
  if (!v.lobes || !$('paramsValue')) return;
  $<HTMLInputElement>('paramsValue').value = String(toSlider(v, v.value));
  $('paramsLabel').textContent = v.params.model === 'translucency' ? ` x${v.value.toFixed(2)}` : ` ${v.value.toFixed(3)}`;
  const play = $<HTMLButtonElement>('paramsPlay');
  if (play) play.textContent = v.playing ? 'pause' : 'play';
  const drive = $<HTMLSelectElement>('paramsDrive');
  if (drive) drive.value = v.drive;
  $<HTMLInputElement>('paramsSpin').checked = v.spinning;
}

function bind(v: ParamsViewer, exposure: string | null) {
  const value = $<HTMLInputElement>('paramsValue');
  if (v.params.model === 'wrinkles') value.max = String(v.range[1]);
  value.oninput = () => { const x = fromSlider(v, Number(value.value)); v.play(false); v.setValue(x); };
  const play = $<HTMLButtonElement>('paramsPlay');
  if (play) play.onclick = () => v.play(!v.playing);
  const drive = $<HTMLSelectElement>('paramsDrive');
  if (drive) drive.onchange = () => { v.setDrive(drive.value as 'slider' | 'compression'); if (drive.value === 'compression') v.play(true); };
  $<HTMLInputElement>('paramsSpin').onchange = (e) => v.spin((e.target as HTMLInputElement).checked);
  bindLightPanel(v, exposure);
  sync(v);
}
