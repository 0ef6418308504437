// What the pages put on `window` for tests and the browser console.
interface Window {
  /** The demo page's wasm session (main.js). */
  plateSculpt: import('../../www/pkg/plate_sculpt.js').PlateSculpt;
  /** The demo page's view (main.js). */
  plateSculptView: import('../../www/plate-sculpt.js').PlateSculptView;
  /** The bunny's OBJ text, handed to the benchmark page by its runner. */
  benchBunny?: string;
}
