// What an embedder writes against plate-sculpt.d.ts; the type check fails
// when the declarations and the module's own types disagree.
import { PlateSculptView, PlateSculptElement, ready, type Readouts, type SceneValue, type ElementErrorType } from '../../www/plate-sculpt.js';

export async function embed(canvas: HTMLCanvasElement): Promise<number> {
  const module: 'webgpu' | 'webgl2' = (await ready()).name;
  const view = await PlateSculptView.create(canvas, { preset: 'fig3', webgl2: false, alt: 'Figure 3' });
  view.addEventListener('change', (event) => {
    const r: Readouts = event.detail;
    console.log(r.D.toFixed(6), r.m, r.region, r.closed, r.centre?.[2]);
  });
  view.addEventListener('error', (event) => console.log(event.detail.doing, event.detail.message, event.detail.type));
  view.setMaterial(20000, 0.3, 0.1);
  view.setForce(-120, 'normal');
  view.set('model', 'exact');
  view.set('mirror', '');
  view.set('E', 20000);
  const status: string = view.status(false) + view.setting('map');
  const glb: Uint8Array = view.exportMesh('glb');
  const plate = view.plate();
  const axis: 'x' | 'y' | 'z' | 'normal' = plate.axis;
  const names: string[] = view.surfaces().map((s) => s.name).concat(view.presets().map((p) => p.id));
  const png: Blob = await view.toBlob('image/png');
  view.release();
  await view.resume();
  const held: number = PlateSculptView.liveDevices + (view.hasDevice ? 1 : 0) + (view.released ? 1 : 0) + view.maxFileBytes();
  view.alt = `${view.module} view`;
  const element = document.querySelector('plate-sculpt');
  const inner: PlateSculptView | null = element instanceof PlateSculptElement ? element.view : null;
  element?.addEventListener('error', (event) => {
    const type: ElementErrorType = event.detail.type;
    console.log(type, event.detail.message);
  });
  element?.addEventListener('input', () => {
    const value: SceneValue | null = element.value;
    console.log(value?.m, value?.plate.q, value?.state, value?.module);
  });
  const snapshot: Blob | undefined = await element?.toBlob('image/webp', 0.9);
  view.destroy();
  return status.length + glb.length + plate.E + axis.length + (inner ? 1 : 0) + view.readouts().undo + names.length + png.size + held + module.length + (snapshot?.size ?? 0);
}

// The declarations describe the implementation: every declared member of
// the view and the element exists in the JavaScript, with a compatible type.
import type { PlateSculptView as ViewImpl } from '../../www/view.js';
import type { PlateSculptElement as ElementImpl } from '../../www/element.js';

type Members<T> = { [K in keyof T]: T[K] };
export const viewIsDeclared = (impl: ViewImpl): Members<PlateSculptView> => impl;
export const elementIsDeclared = (impl: ElementImpl): Members<PlateSculptElement> => impl;
