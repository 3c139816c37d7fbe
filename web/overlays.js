// What the page shows over the scene: the loading and error status, short notices, the controls
// card (keyboard and mouse, touch, or a gamepad, whichever the visitor has), and the toolbar: Copy
// link, Screenshot, and Fullscreen where the Fullscreen API exists (not on iPhone Safari).
const $ = (id) => document.getElementById(id);

const statusBox = $('status');
const statusText = $('status-text');
const notice = $('notice');
const controls = $('controls');
const toolbar = $('toolbar');
const linkBox = $('link-box');
const linkField = $('link-field');
const fullscreen = $('fullscreen');

export function showStatus(text, kind) {
  statusText.textContent = text;
  statusBox.classList.toggle('error', kind === 'error');
  statusBox.hidden = false;
}
export function hideStatus() { statusBox.hidden = true; }
export function setRestoring(on) { statusBox.classList.toggle('restoring', on); }

let noticeTimer = 0;
let noticeSticky = false;
// A short message at the top; `sticky` ones (errors) stay until replaced or cleared.
export function showNotice(text, { sticky = false, error = false } = {}) {
  clearTimeout(noticeTimer);
  notice.textContent = text;
  notice.classList.toggle('error', error);
  notice.hidden = !text;
  noticeSticky = sticky;
  if (!sticky && text) noticeTimer = setTimeout(() => { notice.hidden = true; }, 3500);
}
export function clearStickyNotice() { if (noticeSticky) showNotice(''); }

// --- the controls card ----------------------------------------------------------------------------
// One card, its lines chosen by what the visitor has: the keyboard and mouse, a touch screen, and a
// gamepad once one is connected. On a touch screen it is dismissed by its button or the first touch
// on the scene; with the mouse, clicking it starts walking (pointer lock).
const card = { touch: false, gamepad: false, dismissed: false, walking: false, shown: false };

function row(list, term, desc) {
  const dt = document.createElement('dt');
  const dd = document.createElement('dd');
  for (const part of term) {
    if (typeof part === 'string') dt.append(part);
    else {
      const k = document.createElement('kbd');
      k.textContent = part.key;
      dt.append(k);
    }
  }
  dd.textContent = desc;
  list.append(dt, dd);
}

function renderCard() {
  const button = controls.querySelector('.walk');
  const list = controls.querySelector('dl');
  const hint = controls.querySelector('.hint');
  list.replaceChildren();
  controls.classList.toggle('touch', card.touch);
  if (card.touch) {
    button.textContent = 'Start walking';
    row(list, ['left thumb'], 'walk; at the rim, run');
    row(list, ['drag'], 'look around');
    hint.textContent = 'Tap Settings at the top left for the light, the grass and the shadows.';
  } else {
    button.textContent = 'Click to walk';
    row(list, [{ key: 'W' }, { key: 'A' }, { key: 'S' }, { key: 'D' }, ' or arrows'], 'walk');
    row(list, ['mouse'], 'look around');
    row(list, [{ key: 'Shift' }], 'run');
    row(list, [{ key: 'F' }, ' or ', { key: 'Esc' }], 'free the cursor');
    hint.textContent = 'The panel at the top left changes the light, the grass and the shadows.';
  }
  if (card.gamepad) {
    row(list, ['gamepad'], 'left stick walks, right stick looks');
    row(list, ['LB, RB or L3'], 'run');
  }
  controls.hidden = !card.shown || card.walking || (card.touch && card.dismissed);
}

// `shown`: the page is up (after the first frame); `walking`: the pointer is locked.
export function updateCard(patch) {
  Object.assign(card, patch);
  renderCard();
}
export function cardState() { return { ...card }; }

// --- the toolbar -------------------------------------------------------------------------------------

export function showToolbar(on) { toolbar.hidden = !on; }

// `link()`: the URL of this view; `screenshot()`: a PNG Blob of the scene; `onWalk()`: the card's
// button with the mouse (pointer lock).
// Saves a Blob as a file named `name` (the browser's download: a Blob URL and an <a download>
// click; nothing is uploaded).
export function downloadBlob(blob, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

export function initOverlays({ link, screenshot, onWalk, ready }) {
  controls.addEventListener('click', () => {
    if (card.touch) {
      card.dismissed = true;
      renderCard();
    } else {
      onWalk();
    }
  });

  $('copy-link').addEventListener('click', async () => {
    if (!ready()) return;
    const url = link();
    try {
      await navigator.clipboard.writeText(url);
      linkBox.hidden = true;
      showNotice('Link copied: it opens this view with these settings.');
    } catch (e) {
      // No clipboard (an insecure origin, or permission refused): show the link to copy by hand.
      linkField.value = url;
      linkBox.hidden = false;
      linkField.focus();
      linkField.select();
    }
  });
  $('link-close').addEventListener('click', () => { linkBox.hidden = true; });

  $('screenshot').addEventListener('click', async () => {
    if (!ready()) return;
    try {
      const blob = await screenshot();
      const stamp = new Date().toISOString().replace(/[:T]/g, '-').slice(0, 19);
      downloadBlob(blob, 'meadow-' + stamp + '.png');
    } catch (e) {
      showNotice('The screenshot failed: ' + e.message, { error: true });
    }
  });

  // Fullscreen: the standard API, or WebKit's prefixed one (iPad Safari); hidden where neither
  // exists (iPhone Safari) or the page may not use it (a frame without allowfullscreen).
  const root = document.documentElement;
  const request = root.requestFullscreen || root.webkitRequestFullscreen;
  const enabled = document.fullscreenEnabled ?? document.webkitFullscreenEnabled ?? false;
  const current = () => document.fullscreenElement || document.webkitFullscreenElement || null;
  fullscreen.hidden = !(typeof request === 'function' && enabled);
  const label = () => {
    const on = !!current();
    fullscreen.textContent = on ? 'Exit fullscreen' : 'Fullscreen';
    fullscreen.setAttribute('aria-pressed', String(on));
  };
  label();
  fullscreen.addEventListener('click', async () => {
    try {
      if (current()) await (document.exitFullscreen || document.webkitExitFullscreen).call(document);
      else await request.call(root, { navigationUI: 'hide' });
    } catch (e) {
      showNotice('Fullscreen was refused: ' + (e && e.message ? e.message : e), { error: true });
    }
  });
  document.addEventListener('fullscreenchange', label);
  document.addEventListener('webkitfullscreenchange', label);
}

export function failOverlays() {
  controls.hidden = true;
  toolbar.hidden = true;
}
