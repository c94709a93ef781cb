// A failure anywhere in the page becomes a visible message and `document.title = 'error: ...'`,
// so a person sees it and a headless test can read it (exceptions caught by the page do not
// raise the browser's own `pageerror`).

// An input file that is missing or is not what the preview expects; `file` names it.
export class InputError extends Error {
  constructor(file, reason) {
    super(`${file}: ${reason}`);
    this.name = 'InputError';
    this.file = file;
  }
}

let reported = false;

export function reportError(error) {
  const message = error instanceof Error ? error.message : String(error);
  if (!reported) {
    reported = true;
    document.title = `error: ${message}`;
    const box = document.getElementById('error');
    box.textContent = `HoloStep preview could not load:\n${message}`;
    box.hidden = false;
  }
  // console.error as well, so a strict test that watches the console fails on it too.
  console.error(`holostep preview: ${message}`);
}

export function installGlobalHandlers() {
  window.addEventListener('error', (e) => reportError(e.error || e.message));
  window.addEventListener('unhandledrejection', (e) => reportError(e.reason));
}
