// A plan request (docs/formats.md, "Plan request JSON"), as `holostep plan --request` reads it,
// from a goal picked on the ground: the new plan starts where the shown plan ends (its `final`
// pose, world frame), the goal is given in the world frame, the panel's choices are forced
// unless left on "auto", and the obstacles shown (the file's and the placed ones, world frame:
// the request's frame) are carried, so the plan keeps clear of them.

const round = (v, digits) => Number(v.toFixed(digits));

function pose(p) {
  return [round(p.x_m, 5), round(p.y_m, 5), round(p.heading_deg, 3)];
}

// `from`: {pelvis, left, right} ground poses; `goal`: {x_m, y_m, heading_deg}; `options`:
// {foot, strategy, steps} ("auto" or a value); `bodyHeight_m`: the character's; `obstacles`:
// holostep.obstacles/1 items.
export function planRequest(from, goal, options, bodyHeight_m, obstacles = []) {
  const request = {
    from: { pelvis: pose(from.pelvis), left: pose(from.left), right: pose(from.right) },
    to_world: pose(goal),
    body_height_m: round(bodyHeight_m, 4),
  };
  if (options.foot && options.foot !== 'auto') request.foot = options.foot;
  if (options.strategy && options.strategy !== 'auto') request.strategy = options.strategy;
  if (options.steps !== undefined && options.steps !== 'auto') request.steps = Number(options.steps);
  if (obstacles.length > 0) request.obstacles = obstacles;
  return JSON.stringify(request);
}
