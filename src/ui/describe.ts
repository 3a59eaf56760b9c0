/**
 * Text alternatives for the figures: what each shows, the current values of the parameters it reads, and,
 * for figures of one [L,E], the largest error over all normals (Table 3's entry for the state, computed by
 * the math module), so a screen reader hears the numbers too.
 */
import { maxPixelError } from '../math/index.ts';
import { fmt } from './format.ts';
import { figureRow, type FigureName } from '../figures/registry.ts';
import { choiceWords, PARAMS, type Param, type State } from '../state/params.ts';

/** The figure's text alternative for a state. */
export function describeFigure(name: FigureName, s: Readonly<State>): string {
  const { title, follows: reads } = figureRow(name);
  const settings = reads.map((n) => {
    const p: Param = PARAMS[n],
      v = s[n];
    const shown =
      p.kind === 'choice' ? choiceWords(p, String(v)) : `${v}${p.kind === 'number' ? p.unit : ''}`;
    return `${p.label} ${typeof v === 'boolean' ? (v ? 'on' : 'off') : shown}`;
  });
  let text = `${title}.`;
  if (settings.length > 0) text += ` Settings: ${settings.join(', ')}.`;
  if (reads.includes('le') && reads.includes('r')) {
    // A figure that does not read f (bestf) compares with the paper's f = 4; one that reads the N·L
    // cut-off counts only the normals it leaves.
    const m = maxPixelError(s.le, s.r, reads.includes('f') ? s.f : 4, reads.includes('cutoff') && s.cutoff);
    text += ` Largest error over all normals: ${fmt(m.value, 2)} pixel levels at φ = ${fmt(m.phiDeg, 1)}°, θ = ${fmt(m.thetaDeg, 1)}°.`;
  }
  return text;
}
