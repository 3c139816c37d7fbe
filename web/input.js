// The page's side of input: Pointer Events for mouse, pen and touch alike, translated into what the
// module's shared mapping (src/scene/Controls.h) takes. A pointer that lands on the settings panel
// is the panel's (its position and press go to the interface, on the same frame); elsewhere a
// finger or pen landing in the left part of the screen holds a floating stick (drawn here, in the
// page, crisp at any render scale), anywhere else drags the view; a mouse button asks for pointer
// lock and drags the view until the lock holds. Under pointer lock the module reads the mouse's
// own motion. While the panel's paint tool is on, the mouse button or the first finger on the
// scene paints where it goes instead (no pointer lock is asked for), and the hovering mouse shows
// the brush. Also keeps the page an app while walking: no scrolling, zooming, pull-to-refresh,
// selection or long-press menu, and the canvas sized to the visual viewport (rotation, a mobile
// address bar showing and hiding).
const STICK_RADIUS = 60;      // CSS pixels from the stick's centre to its rim
const STICK_AREA = 0.5;       // the left part of the screen where a thumb holds the stick

// A touch screen as the main pointer (phones, tablets): the interface starts sized for fingers.
export function isTouchDevice() {
  const mq = (q) => typeof window.matchMedia === 'function' && window.matchMedia(q).matches;
  return mq('(pointer: coarse)') || (navigator.maxTouchPoints > 0 && mq('(hover: none)'));
}

// `call(name, types, args)`: the module's C functions, once `ready()`; `locked()`: pointer lock
// holds; `onTouch()`: the first touch or pen on the page; `onSceneTouch()`: a finger or pen
// walking or looking (the controls card gives way).
export function initInput({ canvas, call, ready, locked, onTouch, onSceneTouch }) {
  const stick = document.getElementById('stick');
  const knob = stick.querySelector('.knob');
  const pointers = new Map();  // pointerId -> {role: 'ui' | 'drag' | 'stick' | 'look' | 'paint', x, y, ox, oy, touch}
  let touchSeen = false;

  const num = ['number'];
  const look = (kind, dx, dy) => call('grass_input_look', ['number', 'number', 'number'], [kind, dx, dy]);
  const ui = (x, y, down, present, touch) =>
    call('grass_input_ui', ['number', 'number', 'number', 'number', 'number'], [x, y, down, present, touch]);
  const setStick = (x, y) => call('grass_input_stick', ['number', 'number'], [x, y]);
  const paint = (x, y, down, present) =>
    call('grass_input_paint', ['number', 'number', 'number', 'number'], [x, y, down, present]);
  const painting = () => call('grass_paint_active', [], []) === 1;

  function at(e) {
    const r = canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }

  function showStick(p) {
    stick.style.left = p.ox + 'px';
    stick.style.top = p.oy + 'px';
    knob.style.transform = 'translate(-50%, -50%)';
    stick.hidden = false;
  }
  function moveStick(p) {
    const dx = p.x - p.ox, dy = p.y - p.oy;
    const len = Math.hypot(dx, dy);
    const k = len > STICK_RADIUS ? STICK_RADIUS / len : 1;  // the knob stops at the rim
    knob.style.transform = `translate(calc(-50% + ${dx * k}px), calc(-50% + ${dy * k}px))`;
    stick.classList.toggle('rim', len >= STICK_RADIUS * 0.9);
    setStick(dx / STICK_RADIUS, -dy / STICK_RADIUS);  // up the screen walks forward
  }

  function release(id) {
    const p = pointers.get(id);
    if (!p) return;
    pointers.delete(id);
    if (!ready()) return;
    if (p.role === 'ui') ui(p.x, p.y, 0, 1, p.touch ? 1 : 0);
    else if (p.role === 'drag') call('grass_input_drag', num, [0]);
    else if (p.role === 'paint') paint(p.x, p.y, 0, p.touch ? 0 : 1);  // a mouse still hovers
    else if (p.role === 'stick') {
      stick.hidden = true;
      stick.classList.remove('rim');
      setStick(0, 0);
    }
  }

  canvas.addEventListener('pointerdown', (e) => {
    if (!ready()) return;
    const touch = e.pointerType !== 'mouse';
    if (touch) {
      // No compatibility mouse events after it, and no focus or selection change.
      e.preventDefault();
      if (!touchSeen) {
        touchSeen = true;
        onTouch();
      }
    }
    if (touch && locked()) {
      // A finger after the mouse (a laptop's touch screen): under the lock every pointer reports
      // the locked position, so the lock goes and the next touch counts.
      document.exitPointerLock();
      return;
    }
    const [x, y] = at(e);
    const p = { role: 'look', x, y, ox: x, oy: y, touch };
    if (!touch && e.button !== 0) return;
    if (call('grass_ui_hit', ['number', 'number'], [x, y]) === 1) {
      p.role = 'ui';
      ui(x, y, 1, 1, touch ? 1 : 0);
    } else if (!locked() && painting() && ![...pointers.values()].some((q) => q.role === 'paint')) {
      // The paint tool: this drag paints; the keyboard keeps walking, a second finger walks or looks.
      p.role = 'paint';
      if (!touch) canvas.focus();
      else onSceneTouch();
      paint(x, y, 1, 1);
    } else if (!touch) {
      if (locked()) return;  // the module reads the locked mouse itself
      p.role = 'drag';
      canvas.focus();
      if (canvas.requestPointerLock) {
        try {
          const r = canvas.requestPointerLock();
          if (r && typeof r.catch === 'function') r.catch(() => {});  // refused: the drag still looks
        } catch (err) { /* refused: the drag still looks */ }
      }
      call('grass_input_drag', num, [1]);
    } else {
      const hasStick = [...pointers.values()].some((q) => q.role === 'stick');
      if (!hasStick && x < canvas.clientWidth * STICK_AREA) {
        p.role = 'stick';
        showStick(p);
      }
      onSceneTouch();
    }
    pointers.set(e.pointerId, p);
    try { canvas.setPointerCapture(e.pointerId); } catch (err) { /* a synthetic pointer */ }
  });

  canvas.addEventListener('pointermove', (e) => {
    if (!ready()) return;
    const p = pointers.get(e.pointerId);
    const [x, y] = at(e);
    if (!p) {
      // The mouse hovering: the panel highlights what is under it.
      if (e.pointerType === 'mouse' && !locked()) {
        ui(x, y, 0, 1, 0);
        paint(x, y, 0, 1);  // the brush follows it (shown only while the paint tool is on)
      }
      return;
    }
    const dx = x - p.x, dy = y - p.y;
    p.x = x;
    p.y = y;
    if (p.role === 'ui') ui(x, y, 1, 1, p.touch ? 1 : 0);
    else if (p.role === 'drag') { if (!locked()) look(0, dx, dy); }
    else if (p.role === 'look') look(1, dx, dy);
    else if (p.role === 'stick') moveStick(p);
    else if (p.role === 'paint') paint(x, y, 1, 1);
  });

  for (const type of ['pointerup', 'pointercancel', 'lostpointercapture'])
    canvas.addEventListener(type, (e) => release(e.pointerId));
  canvas.addEventListener('pointerleave', (e) => {
    if (e.pointerType === 'mouse' && !pointers.has(e.pointerId) && ready()) {
      ui(0, 0, 0, 0, 0);
      paint(0, 0, 0, 0);
    }
  });
  // A window that loses focus keeps no finger or button down.
  window.addEventListener('blur', () => { for (const id of [...pointers.keys()]) release(id); });

  // --- an app, not a document ----------------------------------------------------------------------
  const editable = (t) => t instanceof Element && !!t.closest('input, textarea, [contenteditable]');
  // Two-finger pinch and pull-to-refresh arrive as touch moves the browser would act on; the CSS
  // (touch-action, overscroll-behavior) stops most, this the rest (older Safari ignores
  // touch-action on the document).
  document.addEventListener('touchmove', (e) => { if (!editable(e.target)) e.preventDefault(); }, { passive: false });
  for (const type of ['gesturestart', 'gesturechange', 'gestureend'])  // Safari's pinch
    document.addEventListener(type, (e) => e.preventDefault(), { passive: false });
  document.addEventListener('dblclick', (e) => { if (!editable(e.target)) e.preventDefault(); }, { passive: false });
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());  // a long press over the scene
  document.addEventListener('selectstart', (e) => { if (!editable(e.target)) e.preventDefault(); });

  // The canvas takes the visual viewport's size: on a phone it follows rotation and the address bar
  // showing and hiding (100vh is the tallest the viewport gets, not what is visible).
  const root = document.documentElement;
  function fit() {
    const vv = window.visualViewport;
    const w = vv && vv.scale === 1 ? vv.width : window.innerWidth;
    const h = vv && vv.scale === 1 ? vv.height : window.innerHeight;
    root.style.setProperty('--view-width', Math.round(w) + 'px');
    root.style.setProperty('--view-height', Math.round(h) + 'px');
  }
  fit();
  window.addEventListener('resize', fit);
  window.addEventListener('orientationchange', fit);
  if (window.visualViewport) {
    window.visualViewport.addEventListener('resize', fit);
    window.visualViewport.addEventListener('scroll', () => window.scrollTo(0, 0));
  }
}
