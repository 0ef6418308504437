// plate-sculpt, embeddable: the one script a page includes. It exports
// `PlateSculptView` (view.js: a sculpting session on a canvas you own) and
// defines the `<plate-sculpt>` element (element.js). Both are documented in
// docs/embedding.md; their types are in plate-sculpt.d.ts.
import { PlateSculptElement } from './element.js';

export { PlateSculptView } from './view.js';
export { PlateSculptElement } from './element.js';
export { ready } from './loader.js';

if (!customElements.get('plate-sculpt')) customElements.define('plate-sculpt', PlateSculptElement);
