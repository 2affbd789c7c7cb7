// Imported first by main.js, so it runs before the libraries' own start-up: the time (ms since
// navigation start) at which the bundle began to run, after the browser read and parsed the page
// with its data block.
export const BUNDLE_START_MS = performance.now();
