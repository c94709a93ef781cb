// The timeline: a scrubber over the shown plan's duration and a play/pause button. Playing loops.
export function makeTimeline(duration_s, onTime) {
  const scrub = document.getElementById('scrub');
  const play = document.getElementById('play');
  const clock = document.getElementById('clock');
  const state = { time: 0, playing: true, last: null, duration: duration_s };
  const setDuration = (d) => {
    state.duration = d;
    scrub.max = String(d);
    scrub.step = String(Math.max(d / 1000, 0.001));
  };
  setDuration(duration_s);

  const show = (t) => {
    state.time = t;
    scrub.value = String(t);
    clock.textContent = `${t.toFixed(2)} / ${state.duration.toFixed(2)} s`;
    onTime(t);
  };
  const setPlaying = (playing) => {
    state.playing = playing;
    state.last = null;
    play.textContent = playing ? 'Pause' : 'Play';
  };
  play.addEventListener('click', () => setPlaying(!state.playing));
  scrub.addEventListener('input', () => { setPlaying(false); show(Number(scrub.value)); });

  return {
    get time() { return state.time; },
    get playing() { return state.playing; },
    get duration() { return state.duration; },
    setPlaying,
    setDuration,
    show,
    // Called once per animation frame with the frame's timestamp (ms).
    tick(now_ms) {
      if (!state.playing) return false;
      const dt = state.last === null ? 0 : (now_ms - state.last) / 1000;
      state.last = now_ms;
      let t = state.time + dt;
      if (t > state.duration) t = 0;
      show(t);
      return true;
    },
  };
}
