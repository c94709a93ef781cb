// The panel's interactive section: the choices a picked goal is planned with (starting foot,
// strategy, step count: "auto" leaves them to the model), the last plan's outcome, the way back
// to the file's plan, or why the page has no interactive mode.
const kMaxSteps = 16;  // the request's "steps" range (docs/formats.md)

export function makeInteractivePanel() {
  const section = document.getElementById('interactive');
  const steps = document.getElementById('opt-steps');
  for (let n = 0; n <= kMaxSteps; n++) steps.append(new Option(String(n), String(n)));
  const status = document.getElementById('interactive-status');
  const back = document.getElementById('file-plan');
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
    status(text, isError = false) {
      status.textContent = text;
      status.classList.toggle('error', isError);
    },
    onBack(fn) { back.addEventListener('click', fn); },
    showBack(visible) { back.hidden = !visible; },
  };
}
