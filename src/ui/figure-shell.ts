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
