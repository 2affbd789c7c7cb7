// The page's test hook: "#act=STEP,STEP,..." in the URL runs these steps once the page has
// loaded, each through the real DOM event a user's action fires, and records the replay's state
// after each one (written into the self-check as "actions"; browser tests read it with
// --dump-dom). Steps:
//   key:K          a keydown of key K on the page (K: Space, ArrowLeft, ArrowRight, ArrowUp,
//                  ArrowDown, Home, End; "Shift+K" with shift held)
//   wait:MS        waits MS ms (the replay plays on meanwhile when it is playing)
//   frames:N       waits N animation frames; records frame_ms, the time between the first and
//                  the last (the clock the replay advances by while it plays)
//   speed:X        picks X in the speed menu (a change event)
//   scrub:S        moves the scrub slider to S s (an input event)
//   click:I:F      a click (mousemove, mousedown, mouseup, click) on plot panel I (0 = the first)
//                  at the fraction F of its plotting width
//   pick:COLUMN    picks COLUMN in the column picker (a change event)
// State after a step: {step, t (s), playing, speed, speed_menu, scrub, time_text, panels: [titles],
// click_x_range: [t at the plot's left and right edge] for a click}.
const KEYS = { Space: ' ' };

function wait(ms) { return new Promise((resolve) => setTimeout(resolve, ms)); }

function state(step, timeline, plots) {
  return {
    step, t: timeline.t, playing: timeline.playing, speed: timeline.speed, speed_menu: Number(timeline.speedSel.value),
    scrub: Number(timeline.scrub.value), time_text: timeline.timeText.textContent, panels: plots.panels.map((p) => p.title),
  };
}

function fire(el, type, init = {}) {
  const Ctor = type.startsWith('key') ? KeyboardEvent : type.startsWith('mouse') || type === 'click' ? MouseEvent : Event;
  el.dispatchEvent(new Ctor(type, { bubbles: true, cancelable: true, ...init }));
}

// Runs the steps of `spec`; returns the states. A bad step (unknown, or naming what the page does
// not have) ends the run: its state is {step, error} with the reason.
export async function runActions(spec, timeline, plots) {
  const out = [];
  for (const step of spec.split(',').filter((s) => s !== '')) {
    try {
      out.push(await runStep(step, timeline, plots));
    } catch (e) {
      out.push({ step, error: e.message });
      break;
    }
  }
  return out;
}

async function runStep(step, timeline, plots) {
  const [verb, ...args] = step.split(':');
  const extra = {};
  if (verb === 'key') {
    const shift = args[0].startsWith('Shift+');
    const name = shift ? args[0].slice(6) : args[0];
    fire(document.body, 'keydown', { key: KEYS[name] || name, code: name, shiftKey: shift });
  } else if (verb === 'wait') {
    await wait(Number(args[0]));
  } else if (verb === 'frames') {
    const stamps = [];
    await new Promise((resolve) => {
      const tick = (now) => { stamps.push(now); if (stamps.length > Number(args[0])) resolve(); else requestAnimationFrame(tick); };
      requestAnimationFrame(tick);
    });
    extra.frame_ms = stamps[stamps.length - 1] - stamps[0];
    extra.t_first_frame = extra.t_before;
  } else if (verb === 'speed') {
    timeline.speedSel.value = args[0];
    if (timeline.speedSel.value !== args[0]) throw new Error(`test step '${step}': the speed menu has no ${args[0]}x`);
    fire(timeline.speedSel, 'change');
  } else if (verb === 'scrub') {
    timeline.scrub.value = args[0];
    fire(timeline.scrub, 'input');
  } else if (verb === 'click') {
    const panel = plots.panels[Number(args[0])];
    if (!panel) throw new Error(`test step '${step}': there is no plot panel ${args[0]}`);
    plots.draw(panel);
    const over = panel.plot.over, box = over.getBoundingClientRect();
    const at = { clientX: box.left + Number(args[1]) * box.width, clientY: box.top + box.height / 2, button: 0 };
    // What a real click fires, in order (uPlot drops a click whose mousedown and mouseup differ: a drag).
    for (const type of ['mouseenter', 'mousemove', 'mousedown', 'mouseup', 'click']) fire(over, type, { ...at, buttons: type === 'mousedown' ? 1 : 0 });
    extra.click_x_range = [panel.plot.posToVal(0, 'x'), panel.plot.posToVal(box.width, 'x')];
  } else if (verb === 'pick') {
    const sel = document.getElementById('column-picker');
    sel.value = args[0];
    if (sel.value !== args[0]) throw new Error(`test step '${step}': the column picker has no column '${args[0]}'`);
    fire(sel, 'change');
  } else {
    throw new Error(`unknown test step '${step}' in #act= (expected key, wait, speed, scrub, click or pick)`);
  }
  return { ...state(step, timeline, plots), ...extra };
}
