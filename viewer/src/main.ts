// prtkit viewer: relight a PRT bake in real time (docs/viewer.md).
// Orbit with the left mouse button; rotate the lighting with shift+drag or right-drag; drop a .hdr to light
// with it. The PRT shading and SH code are three-prt's (js/three-prt); the modules here are the page:
//   stage.ts (renderer, camera, output pass)   data.ts (payload loading)   transferSets.ts (sets -> materials)
//   viewer.ts (mesh, probes, light rotation)   sun.ts (sun + shadow map)  output.ts (background, tone map)
//   ui.ts (panel, light drag, drop)            probeUpload.ts (.hdr upload)  stats.ts (info line, timings)
//   ldprtUi.ts, ldprtViewer.ts (an LDPRT payload: the skinned glTF, its animations, full/table evaluation)
//   volumeMode.ts (a moving object lit by a probe volume; prvMode.ts: by a PRV)
//   paramsUi.ts, paramsViewer.ts (a .prtp: thickness-scale / amplitude slider, lobes made per vertex)
// window.prtViewer = {ready, errors, viewer} is the page's scripting API (benchmarks and tests drive it).
import { bindUi, panelEvents, showMessage } from './ui';
import { isLDPRTManifest, startLDPRT } from './ldprtUi';
import { isParamsManifest, startParams } from './paramsUi';
import { Viewer } from './viewer';
import { attachVolume, type VolumeMode } from './volumeMode';

declare global {
  interface Window { prtViewer: { ready: boolean; errors: string[]; viewer: Viewer; volume?: VolumeMode | null } }
}

async function start() {
  const params = new URLSearchParams(location.search);
  const manifestUrl = params.get('data') ?? 'data/manifest.json';
  if (await isLDPRTManifest(manifestUrl)) return startLDPRT(params, manifestUrl, showMessage);   // ldprtUi.ts
  if (await isParamsManifest(manifestUrl)) return startParams(params, manifestUrl, showMessage); // paramsUi.ts
  let viewer: Viewer | undefined;
  viewer = new Viewer(document.getElementById('view') as HTMLCanvasElement, new URL('.', location.href),
                      panelEvents(params.get('exposure'), () => viewer), params.get('msaa'));
  const api: Window['prtViewer'] = window.prtViewer = { ready: false, errors: [], viewer };
  try {
    await viewer.load(manifestUrl, { probe: params.get('probe'), set: params.get('set') });
    bindUi(viewer, params.get('exposure'));
    viewer.localLights?.bindPanel(document.getElementById('panel') as HTMLElement);
    api.volume = await attachVolume(viewer);       // volume mode: prtkit view --volume --object (volumeMode.ts)
    api.ready = true;
  } catch (err) {
    const msg = `could not load the data: ${(err as Error).message}`;
    api.errors.push(msg);
    showMessage(msg);
    console.error(msg);
  }
}

start();
