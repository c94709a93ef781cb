// The side panel: the plan's choices (starting foot, step count, strategy, target) beside the
// captured take's, and notes on anything the viewer had to assume.
import { relativePose } from './ground_frame.js';

// The model's probability of a chosen value, when the plan carries it as {value: p} under
// probabilities[key] (holostep.plan/1 leaves the layout to the planner; unknown layouts are
// simply not shown).
function probabilityOf(plan, key, value) {
  const table = plan.probabilities && plan.probabilities[key];
  if (!table || typeof table !== 'object') return '';
  const p = Array.isArray(table) ? table[value] : table[String(value)];
  return Number.isFinite(p) ? ` (p ${p.toFixed(2)})` : '';
}

function targetText(t) {
  if (!t) return '—';
  const side = t.dx_m >= 0 ? 'right' : 'left';
  const fwd = t.dy_m >= 0 ? 'fwd' : 'back';
  return `${Math.abs(t.dx_m).toFixed(2)} m ${side}, ${Math.abs(t.dy_m).toFixed(2)} m ${fwd}, ` +
    `γ ${Number.isFinite(t.gamma_deg) ? t.gamma_deg.toFixed(0) : '?'}°`;
}

export function planTarget(plan) {
  return relativePose(plan.start.pelvis, plan.final.pelvis);
}

export function fillPanel(plan, take, notes) {
  const rows = [
    ['starting foot', plan.startingFoot + probabilityOf(plan, 'starting_foot', plan.startingFoot),
      take ? (take.startingFoot ?? 'none (not at rest)') : '—'],
    ['steps', String(plan.stepCount) + probabilityOf(plan, 'step_count', plan.stepCount),
      take ? String(take.stepCount) : '—'],
    ['strategy', plan.strategy.replace(/_/g, ' ') + probabilityOf(plan, 'strategy', plan.strategy),
      take ? (take.strategy ?? '—').replace(/_/g, ' ') : '—'],
    ['target', targetText(planTarget(plan)), take ? targetText(take.target) : '—'],
    ['duration', `${plan.durationS.toFixed(2)} s`, '—'],
  ];
  const body = document.querySelector('#choices tbody');
  body.replaceChildren(...rows.map((cells) => {
    const tr = document.createElement('tr');
    for (const [i, text] of cells.entries()) {
      const cell = document.createElement(i === 0 ? 'th' : 'td');
      cell.textContent = text;
      tr.append(cell);
    }
    return tr;
  }));
  if (!take) notes.push('no captured take given: the captured column is empty');
  if (plan.extrapolated) notes.push('the goal lies outside the data the model was fitted on (extrapolated)');
  for (const o of plan.overrides) {
    notes.push(o && typeof o === 'object' && 'what' in o
      ? `planner override: ${o.what} ${o.requested ?? ''} → ${o.used ?? ''}${o.limit ? ` (${o.limit})` : ''}`
      : `planner override: ${JSON.stringify(o)}`);
  }
  document.getElementById('notes').replaceChildren(...notes.map((n) => {
    const li = document.createElement('li');
    li.textContent = n;
    return li;
  }));
}
