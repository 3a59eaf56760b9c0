/**
 * The embedding guide's first part: the <renh-figure> element and the iframe form, each with a snippet and
 * a live example, the messages a frame posts, and each figure's smallest legible frame (from the frames
 * of src/figures/frames.ts, so the guide cannot drift from what the embed page does).
 */
import { FRAMES } from '../figures/frames.ts';
import { FIGURE_NAMES } from '../figures/names.ts';

/** A `<pre><code>` block holding `text`. */
function snippet(text: string): HTMLElement {
  const pre = document.createElement('pre');
  const code = document.createElement('code');
  code.textContent = text;
  pre.append(code);
  return pre;
}

/** The table of each figure's natural and smallest legible frame. */
function framesTable(): HTMLTableElement {
  const table = document.createElement('table');
  table.className = 'params';
  table.createCaption().textContent =
    'Each figure’s natural frame (the element’s aspect ratio) and the smallest frame it is drawn legibly in';
  const head = table.createTHead().insertRow();
  for (const t of ['fig', 'natural frame', 'smallest legible frame', 'in a smaller frame']) {
    const th = document.createElement('th');
    th.scope = 'col';
    th.textContent = t;
    head.append(th);
  }
  const body = table.createTBody();
  for (const fig of FIGURE_NAMES) {
    const { frame, minFrame, scrolls, relayouts } = FRAMES[fig];
    const smaller = scrolls
      ? 'scrolls (the rows keep their size)'
      : fig === 'surface'
        ? 'shows its heatmap, with a note'
        : relayouts
          ? 'takes its compact layout: fewer ticks, short titles, no caption, a small legend or none'
          : 'is scaled down to fit, labels and all';
    const row = body.insertRow();
    for (const t of [fig, `${frame.width}×${frame.height}`, `${minFrame.width}×${minFrame.height}`, smaller])
      row.insertCell().textContent = t;
  }
  return table;
}

/** Whether this is the offline edition (npm run build:offline), which has no embed page to frame. */
const OFFLINE = import.meta.env.MODE === 'offline';

/** What stands for a live example in the offline edition. */
function offlineNote(): HTMLParagraphElement {
  return Object.assign(document.createElement('p'), {
    textContent: '(The live example needs the site served; this is the offline edition.)',
  });
}

/** The guide's live iframe example: Table 1's curve, loaded when it nears the view. */
function exampleFrame(embed: string): HTMLIFrameElement {
  const frame = document.createElement('iframe');
  frame.src = `${embed}?fig=fcurve&theme=light`;
  frame.loading = 'lazy';
  frame.title = 'Table 1 as a curve, embedded';
  frame.width = '480';
  frame.height = '320';
  frame.style.border = '0';
  frame.style.maxWidth = '100%';
  return frame;
}

/** Renders the element's and the iframe's guide into `host`, with live examples served from this site. */
export function renderElementDocs(host: HTMLElement): void {
  const script = new URL('renh-figure.js', location.href).href;
  const embed = new URL('embed.html', location.href).href;
  // The offline edition is one file with no embed page beside it: its guide shows the snippets only.
  const element = OFFLINE ? offlineNote() : document.createElement('renh-figure');
  element.setAttribute('fig', 'sphere');
  element.setAttribute('le', '120');
  element.setAttribute('r', '20');
  element.setAttribute('height', '240');
  const frame = OFFLINE ? offlineNote() : exampleFrame(embed);
  const h3 = (t: string) => Object.assign(document.createElement('h3'), { textContent: t });
  const p = (t: string) => Object.assign(document.createElement('p'), { textContent: t });
  host.replaceChildren(
    h3('The <renh-figure> element'),
    p(
      'One script, then one element per figure. The element renders an iframe on the embed page beside the ' +
        'script (so a sub-path or another origin works; the host must send Access-Control-Allow-Origin for the ' +
        'script, as GitHub Pages and most static hosts do), the container’s full width at the figure’s natural ' +
        'aspect ratio, or height="PX" high. Its other attributes are the URL parameters below; it forwards only ' +
        'those, and re-renders when one changes. It dispatches a ready event (detail: the renh:ready message) ' +
        'and an error event (detail: the renh:error message), and shows the error’s note under the figure.',
    ),
    snippet(
      `<script type="module" src="${script}"></script>\n<renh-figure fig="sphere" le="120" r="20" height="240"></renh-figure>`,
    ),
    element,
    h3('The iframe'),
    p('The same figure without the script: an iframe on embed.html with the parameters in its query.'),
    snippet(
      `<iframe src="${embed}?fig=fcurve&theme=light" title="…" width="480" height="320" style="border:0"></iframe>`,
    ),
    frame,
    h3('Messages to the parent page'),
    p(
      'renh:ready, once the figure is drawn (off screen too): { type: "renh:ready", fig, params, notes }, ' +
        'params being the parameters in force after clamping (by URL key; size is "auto" for the sphere’s ' +
        'default) and notes the notes the frame shows. renh:error, before it, when the request was not met as ' +
        'asked (an unknown figure, a value clamped or replaced, a figure that could not be drawn): ' +
        '{ type: "renh:error", fig, message, notes }. Messages are posted to any origin and carry no markup.',
    ),
    h3('Fitting the frame'),
    p(
      'pad=PX (default 4) keeps the figure off the frame’s edge; black canvases get a visible edge. The ' +
        'sphere’s size=auto (the default in an embed) draws the largest sphere the frame holds, and outline=1 ' +
        'rounds it and draws its rim. Figures 2 and 3 take the largest cells the frame holds, Figure 3 in its ' +
        'transposed layout (the exponents down, the shapes across) when that gives larger ones, as in a 4:3 ' +
        'frame; a table in a frame larger than it grows, type and all, up to twice its size. Below its ' +
        'smallest legible frame a plot takes a compact layout (fewer ticks, short titles, the legend small or ' +
        'gone), a three.js figure or diagram is scaled down to fit and leaves out what it can spare (Figure 2’s ' +
        'r button, which the URL sets; the identity explorer’s vector coordinates, which its sphere shows), the ' +
        'tables scroll, and Figure 5’s 3-D surface shows its heatmap (with a note saying so). theme and pad are ' +
        'taken by every figure.',
    ),
    framesTable(),
  );
  if (!OFFLINE) liveWhenNear(host, script);
}

/** Loads the element's script (which renders the live <renh-figure>) once the guide comes within a screen of view. */
function liveWhenNear(host: HTMLElement, script: string): void {
  const io = new IntersectionObserver(
    (entries) => {
      if (!entries.some((e) => e.isIntersecting)) return;
      io.disconnect();
      if (document.querySelector(`script[src="${script}"]`)) return;
      const tag = document.createElement('script');
      tag.type = 'module';
      tag.src = script;
      document.head.append(tag);
    },
    { rootMargin: '100% 0px' },
  );
  io.observe(host);
}
