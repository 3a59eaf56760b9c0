/**
 * `<renh-figure fig="surface" le="120" r="20">`: one figure of the paper in a docs page, from
 * renh-figure.js alone (built as its own small module, vite-plugins/renh-figure-entry.ts). It renders an
 * iframe on embed.html next to its own script (so a sub-path or another origin works), the container's
 * full width at the figure's natural aspect ratio (its frame, figures/frames.ts) or `height` px, and renders it
 * again when an attribute changes. Only the parameter table's URL keys are forwarded, URL-encoded; the
 * embed page validates their values. It dispatches `ready` and `error` events with the frame's message.
 */
import { FRAMES } from '../figures/frames.ts';
import { isFigureName } from '../figures/names.ts';
import { PARAMS, urlKey, type ParamName } from '../state/params.ts';
import type { ErrorMessage, ReadyMessage } from './messages.ts';

/** The URL keys the element forwards: the parameter table's, nothing else. */
const KEYS = (Object.keys(PARAMS) as ParamName[]).map(urlKey);

/** The longest attribute value forwarded (longer ones are cut, with a note): no URL grows without bound. */
const MAX_VALUE = 64;

/** The embed page beside this script. */
const EMBED = new URL(/* @vite-ignore */ 'embed.html', import.meta.url);

/** The frame's height attribute in CSS px, when it is a sane number. */
function heightPx(raw: string | null): number | null {
  if (raw === null) return null;
  const v = /^\d{2,4}$/.test(raw.trim()) ? Number(raw) : NaN;
  return v >= 100 && v <= 4000 ? v : null;
}

/** The custom element: one iframe, one note line, events for the frame's messages. */
export class RenhFigure extends HTMLElement {
  static readonly observedAttributes = [...KEYS, 'height'];
  private readonly frame = document.createElement('iframe');
  private readonly note = document.createElement('p');
  private queued = false;
  private cutNote = '';
  private listening = false;
  private readonly onMessage = (e: MessageEvent<unknown>) => {
    if (e.source === this.frame.contentWindow && e.origin === EMBED.origin) this.receive(e.data);
  };

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    Object.assign(this.frame.style, { display: 'block', width: '100%', border: '0' });
    Object.assign(this.note.style, { margin: '0.25em 0', font: '0.85em/1.4 system-ui, sans-serif' });
    this.note.hidden = true;
    this.note.setAttribute('role', 'status');
    root.append(this.frame, this.note);
  }

  connectedCallback(): void {
    this.style.display ||= 'block';
    if (!this.listening) addEventListener('message', this.onMessage);
    this.listening = true;
    this.render();
  }

  disconnectedCallback(): void {
    removeEventListener('message', this.onMessage);
    this.listening = false;
  }

  attributeChangedCallback(): void {
    if (this.queued || !this.isConnected) return;
    this.queued = true;
    queueMicrotask(() => {
      this.queued = false;
      this.render();
    });
  }

  /** Points the iframe at the figure the attributes describe, sized to the container. */
  private render(): void {
    const q = new URLSearchParams();
    const cut: string[] = [];
    for (const key of KEYS) {
      const raw = this.getAttribute(key);
      if (raw === null) continue;
      if (raw.length > MAX_VALUE) cut.push(key);
      q.set(key, raw.slice(0, MAX_VALUE));
    }
    const fig = this.getAttribute('fig') ?? '';
    const name = isFigureName(fig) ? fig : 'sphere';
    const { frame } = FRAMES[name];
    const h = heightPx(this.getAttribute('height'));
    this.frame.style.height = h === null ? 'auto' : `${h}px`;
    this.frame.style.aspectRatio = h === null ? `${frame.width} / ${frame.height}` : '';
    this.frame.title = `R.E versus N.H Specular Highlights: figure “${name}”`;
    this.cutNote = cut.length > 0 ? `Too long, cut to ${MAX_VALUE} characters: ${cut.join(', ')}.` : '';
    const src = new URL(EMBED);
    src.search = q.toString();
    if (this.frame.src !== src.href) {
      this.removeAttribute('data-ready');
      this.say('');
      this.frame.src = src.href;
    }
  }

  /** Shows the cut note and `text` (as text) under the figure, or hides the note when both are empty. */
  private say(text: string): void {
    this.note.textContent = [this.cutNote, text].filter(Boolean).join(' ');
    this.note.hidden = this.note.textContent === '';
  }

  /** Re-dispatches a frame's `renh:ready` / `renh:error` as a `ready` / `error` event. */
  private receive(data: unknown): void {
    const msg = data as Partial<ReadyMessage | ErrorMessage> | null;
    if (msg?.type === 'renh:ready') {
      this.setAttribute('data-ready', 'true');
      this.dispatchEvent(new CustomEvent('ready', { detail: msg }));
    } else if (msg?.type === 'renh:error') {
      this.say(`Note: ${String(msg.message)}`);
      this.dispatchEvent(new CustomEvent('error', { detail: msg }));
    }
  }
}

if (!customElements.get('renh-figure')) customElements.define('renh-figure', RenhFigure);
