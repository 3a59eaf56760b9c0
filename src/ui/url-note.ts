/**
 * The note for a URL's corrected parameters: one line that opens, on demand, to the list (at most a
 * screenful, scrolled), so that however long the URL the figures keep their room.
 */
import { summariseNotes } from '../state/url.ts';

/** Appends the note for `notes` to `host` (nothing when there are none); returns it. */
export function showUrlNotes(host: HTMLElement, notes: readonly string[]): HTMLElement | null {
  if (notes.length === 0) return null;
  const { line, details } = summariseNotes(notes);
  const box = document.createElement('details');
  box.className = 'figure-note url-note';
  const summary = document.createElement('summary');
  summary.textContent = line;
  const list = document.createElement('ul');
  for (const text of details) {
    const item = document.createElement('li');
    item.textContent = text;
    list.append(item);
  }
  box.append(summary, list);
  host.append(box);
  return box;
}
