/** The shell every 2-D figure is built in: its <figure>, its body, a status line for slow work and its caption. */

/** A figure's shell: the <figure>, its status line (role="status") and its caption. */
export interface FigureShell {
  figure: HTMLElement;
  status: HTMLElement;
  caption: HTMLElement;
}

/** Builds `<figure class>` holding `body`, then a status line of class `statusClass` and a caption, appended to `root`. */
export function figureShell(
  root: HTMLElement,
  className: string,
  body: readonly HTMLElement[],
  statusClass: string,
  captionClass = '',
): FigureShell {
  const figure = document.createElement('figure');
  figure.className = className;
  const status = document.createElement('p');
  status.className = statusClass;
  status.setAttribute('role', 'status');
  const caption = document.createElement('figcaption');
  if (captionClass) caption.className = captionClass;
  figure.append(...body, status, caption);
  root.append(figure);
  return { figure, status, caption };
}

/** A figure's "updating" mark (aria-busy and a status line) for redraws held back during a drag. */
export function updatingMark(
  figure: HTMLElement,
  text = 'Updating when the control settles…',
): (on: boolean) => void {
  // While any holder has it on (calls with true and false come in pairs), the figure has aria-busy="true"
  // and a short role="status" line over its top corner (absolutely placed, so the page does not move under
  // the pointer).
  const note = document.createElement('p');
  note.className = 'figure-updating';
  note.setAttribute('role', 'status');
  note.textContent = text;
  let holders = 0;
  return (on) => {
    holders = Math.max(0, holders + (on ? 1 : -1));
    if (holders > 0) {
      figure.setAttribute('aria-busy', 'true');
      if (!note.isConnected) figure.prepend(note);
    } else {
      figure.removeAttribute('aria-busy');
      note.remove();
    }
  };
}
