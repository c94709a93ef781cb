// The panel's interactive section: the choices a picked goal is planned with (starting foot,
// strategy, step count: "auto" leaves them to the model), the last plan's outcome, the way back
// to the file's plan, the obstacles the user places (on or off, their radius, clearing them), or
// why the page has no interactive mode.
const kMaxSteps = 16;  // the request's "steps" range (docs/formats.md)

export function makeInteractivePanel() {
  const section = document.getElementById('interactive');
  const steps = document.getElementById('opt-steps');
  for (let n = 0; n <= kMaxSteps; n++) steps.append(new Option(String(n), String(n)));
  const status = document.getElementById('interactive-status');
  const back = document.getElementById('file-plan');
  const place = document.getElementById('opt-place');
  const radius = document.getElementById('opt-radius');
  return {
    show() {
      section.hidden = false;
      document.getElementById('legend-goal').hidden = false;
    },
    unavailable(reason) {
      const off = document.getElementById('interactive-off');
      off.textContent = `No interactive mode: ${reason}`;
      off.hidden = false;
    },
    options: () => ({
      foot: document.getElementById('opt-foot').value,
      strategy: document.getElementById('opt-strategy').value,
      steps: steps.value,
    }),
    // Whether a press on the ground places an obstacle rather than picking a goal.
    placing: () => place.checked,
    // The radius a placed circle gets (m), or NaN when the field holds no number.
    radius_m: () => (radius.value.trim() === '' ? NaN : Number(radius.value)),
    onClearObstacles(fn) { document.getElementById('clear-obstacles').addEventListener('click', fn); },
    status(text, isError = false) {
      status.textContent = text;
      status.classList.toggle('error', isError);
    },
    onBack(fn) { back.addEventListener('click', fn); },
    showBack(visible) { back.hidden = !visible; },
  };
}
