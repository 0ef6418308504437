// What an embedder writes against plate-sculpt.d.ts; the type check fails
// when the declarations and the module's own types disagree.
import { PlateSculptView, PlateSculptElement, ready, type Readouts } from '../../www/plate-sculpt.js';

export async function embed(canvas: HTMLCanvasElement): Promise<number> {
  const module: 'webgpu' | 'webgl2' = (await ready()).name;
  const view = await PlateSculptView.create(canvas, { preset: 'fig3', webgl2: false });
  view.addEventListener('change', (event) => {
    const r: Readouts = event.detail;
    console.log(r.D.toFixed(6), r.m, r.region, r.closed, r.centre?.[2]);
  });
  view.addEventListener('error', (event) => console.log(event.detail.doing, event.detail.message));
  view.setMaterial(20000, 0.3, 0.1);
  view.setForce(-120, 'normal');
  const glb: Uint8Array = view.exportMesh('glb');
  const plate = view.plate();
  const axis: 'x' | 'y' | 'z' | 'normal' = plate.axis;
  const names: string[] = view.surfaces().map((s) => s.name).concat(view.presets().map((p) => p.id));
  const limit: number = view.maxFileBytes() + (view.module === module ? 1 : 0);
  const element = document.querySelector('plate-sculpt');
  const inner: PlateSculptView | null = element instanceof PlateSculptElement ? element.view : null;
  view.destroy();
  return glb.length + plate.E + axis.length + (inner ? 1 : 0) + view.readouts().undo + names.length + limit;
}

// The declarations describe the implementation: every declared member of
// the view and the element exists in the JavaScript, with a compatible type.
import type { PlateSculptView as ViewImpl } from '../../www/view.js';
import type { PlateSculptElement as ElementImpl } from '../../www/element.js';

type Members<T> = { [K in keyof T]: T[K] };
export const viewIsDeclared = (impl: ViewImpl): Members<PlateSculptView> => impl;
export const elementIsDeclared = (impl: ElementImpl): Members<PlateSculptElement> => impl;
