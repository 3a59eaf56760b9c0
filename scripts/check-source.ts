/**
 * Checks the shape of src/ that the type checker and the linter do not: no import cycles (static
 * imports, re-exports and dynamic import(); type-only imports are erased by the build and cannot form a
 * load-order cycle, so they are not edges), nothing outside src/embed/ imports from src/embed/ (the embed
 * page's entry), no function longer than MAX_FUNCTION_LINES, and a one-line JSDoc on every exported
 * function (details go in the body or src/math/NOTES.md). Prints each problem and exits 1.
 * Run: `npx tsx scripts/check-source.ts` (part of `npm test`).
 */
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, normalize, relative, sep } from 'node:path';
import ts from 'typescript';

/** The longest function (in lines, nested functions included) the check lets through. */
export const MAX_FUNCTION_LINES = 80;

/** A module's value imports, as paths relative to the source root, its over-long functions and badly documented exports. */
export interface ModuleFacts {
  imports: string[];
  longFunctions: { name: string; line: number; lines: number }[];
  /** Exported functions without a JSDoc, or with one of more than one line of text. */
  undocumented: { name: string; line: number; lines: number }[];
}

/** Whether `node` is an exported function: a function declaration, or a const set to an arrow or function expression. */
function exportedFunction(node: ts.Node): ts.Node | null {
  const exported = (n: ts.Node) =>
    ts.canHaveModifiers(n) && (ts.getModifiers(n) ?? []).some((m) => m.kind === ts.SyntaxKind.ExportKeyword);
  if (ts.isFunctionDeclaration(node) && node.body && exported(node)) return node;
  if (!ts.isVariableStatement(node) || !exported(node)) return null;
  const init = node.declarationList.declarations[0]?.initializer;
  return init && (ts.isArrowFunction(init) || ts.isFunctionExpression(init)) ? node : null;
}

/** The lines of text in `node`'s JSDoc (0 when it has none). */
function jsDocLines(node: ts.Node, source: ts.SourceFile): number {
  const docs = ts.getJSDocCommentsAndTags(node).filter(ts.isJSDoc);
  const doc = docs.at(-1);
  if (!doc) return 0;
  const text = source.text.slice(doc.getStart(source), doc.getEnd());
  return text
    .replace(/^\/\*\*|\*\/$/g, '')
    .split('\n')
    .map((l) => l.replace(/^\s*\*?/, '').trim())
    .filter((l) => l !== '').length;
}

/** Whether an import declaration brings in values at run time (not `import type`, not all-`type` names). */
function importsValues(node: ts.ImportDeclaration): boolean {
  const clause = node.importClause;
  if (!clause) return true;
  if (clause.phaseModifier === ts.SyntaxKind.TypeKeyword) return false;
  if (clause.name) return true;
  const bindings = clause.namedBindings;
  if (!bindings || ts.isNamespaceImport(bindings)) return true;
  return bindings.elements.length === 0 || bindings.elements.some((e) => !e.isTypeOnly);
}

/** Whether an export declaration re-exports values from another module. */
function reexportsValues(node: ts.ExportDeclaration): boolean {
  if (!node.moduleSpecifier || node.isTypeOnly) return false;
  const clause = node.exportClause;
  return !clause || !ts.isNamedExports(clause) || clause.elements.some((e) => !e.isTypeOnly);
}

/** A readable name for a function node. */
function functionName(node: ts.Node): string {
  const named = node as { name?: ts.Node };
  if (named.name && ts.isIdentifier(named.name)) return named.name.text;
  const parent = node.parent as ts.Node | undefined;
  if (parent && ts.isVariableDeclaration(parent) && ts.isIdentifier(parent.name)) return parent.name.text;
  if (parent && ts.isPropertyAssignment(parent) && ts.isIdentifier(parent.name)) return parent.name.text;
  return '(anonymous)';
}

/** The relative module specifiers a module loads at run time, and its functions over the limit. */
export function moduleFacts(fileName: string, text: string, maxLines = MAX_FUNCTION_LINES): ModuleFacts {
  const source = ts.createSourceFile(fileName, text, ts.ScriptTarget.Latest, true);
  const imports: string[] = [];
  const longFunctions: ModuleFacts['longFunctions'] = [];
  const undocumented: ModuleFacts['undocumented'] = [];
  const visit = (node: ts.Node) => {
    const fn = exportedFunction(node);
    if (fn) {
      const lines = jsDocLines(fn, source);
      if (lines !== 1)
        undocumented.push({
          name: ts.isFunctionDeclaration(fn)
            ? (fn.name?.text ?? 'default')
            : functionName((fn as ts.VariableStatement).declarationList.declarations[0]!.initializer!),
          line: source.getLineAndCharacterOfPosition(fn.getStart(source)).line + 1,
          lines,
        });
    }
    if (ts.isImportDeclaration(node) && importsValues(node) && ts.isStringLiteral(node.moduleSpecifier))
      imports.push(node.moduleSpecifier.text);
    else if (ts.isExportDeclaration(node) && reexportsValues(node) && node.moduleSpecifier)
      imports.push((node.moduleSpecifier as ts.StringLiteral).text);
    else if (
      ts.isCallExpression(node) &&
      node.expression.kind === ts.SyntaxKind.ImportKeyword &&
      node.arguments[0] &&
      ts.isStringLiteralLike(node.arguments[0])
    )
      imports.push(node.arguments[0].text);
    if (ts.isFunctionLike(node) && 'body' in node && node.body) {
      const start = source.getLineAndCharacterOfPosition(node.getStart(source)).line;
      const end = source.getLineAndCharacterOfPosition(node.getEnd()).line;
      if (end - start + 1 > maxLines)
        longFunctions.push({ name: functionName(node), line: start + 1, lines: end - start + 1 });
    }
    ts.forEachChild(node, visit);
  };
  visit(source);
  return { imports, longFunctions, undocumented };
}

/** The graph of `files` (path → text, paths relative to one root, `/`-separated): each file's local imports. */
export function importGraph(files: ReadonlyMap<string, string>): Map<string, string[]> {
  const graph = new Map<string, string[]>();
  for (const [file, text] of files) {
    const local = moduleFacts(file, text)
      .imports.filter((spec) => spec.startsWith('.'))
      .map((spec) =>
        normalize(join(dirname(file), spec))
          .split(sep)
          .join('/'),
      )
      .filter((target) => files.has(target));
    graph.set(file, [...new Set(local)]);
  }
  return graph;
}

/** Every cycle of `graph`, one per strongly connected component, as the path round it (first file repeated). */
export function findCycles(graph: ReadonlyMap<string, readonly string[]>): string[][] {
  // Tarjan's strongly connected components, then one cycle through each component of two or more files
  // (or one file importing itself).
  let counter = 0;
  const index = new Map<string, number>(),
    low = new Map<string, number>(),
    onStack = new Set<string>(),
    stack: string[] = [],
    components: string[][] = [];
  const connect = (v: string) => {
    index.set(v, counter);
    low.set(v, counter++);
    stack.push(v);
    onStack.add(v);
    for (const w of graph.get(v) ?? []) {
      if (!index.has(w)) {
        connect(w);
        low.set(v, Math.min(low.get(v)!, low.get(w)!));
      } else if (onStack.has(w)) low.set(v, Math.min(low.get(v)!, index.get(w)!));
    }
    if (low.get(v) !== index.get(v)) return;
    const component: string[] = [];
    let w: string;
    do {
      w = stack.pop()!;
      onStack.delete(w);
      component.push(w);
    } while (w !== v);
    if (component.length > 1 || (graph.get(v) ?? []).includes(v)) components.push(component);
  };
  for (const v of [...graph.keys()].sort()) if (!index.has(v)) connect(v);
  return components.map((c) => cycleWithin(graph, new Set(c)));
}

/** A shortest path from the component's first file (alphabetically) back to itself, inside the component. */
function cycleWithin(graph: ReadonlyMap<string, readonly string[]>, members: ReadonlySet<string>): string[] {
  const start = [...members].sort()[0]!;
  const previous = new Map<string, string>();
  const queue = [start];
  while (queue.length > 0) {
    const v = queue.shift()!;
    for (const w of graph.get(v) ?? []) {
      if (!members.has(w)) continue;
      if (w === start) {
        const path = [start];
        for (let u = v; u !== start; u = previous.get(u)!) path.unshift(u);
        // path: the files after `start`, in order, then `start` again.
        return [start, ...path];
      }
      if (!previous.has(w)) {
        previous.set(w, v);
        queue.push(w);
      }
    }
  }
  return [start, start];
}

/** Imports of `folder` (e.g. 'embed') from files outside it: `file -> target` pairs. */
export function importsInto(graph: ReadonlyMap<string, readonly string[]>, folder: string): string[] {
  const inside = (f: string) => f.startsWith(`${folder}/`);
  return [...graph].flatMap(([file, targets]) =>
    inside(file) ? [] : targets.filter(inside).map((t) => `${file} -> ${t}`),
  );
}

/** Every .ts file under `dir`, keyed by its path relative to `dir`. */
function readSources(dir: string): Map<string, string> {
  const files = new Map<string, string>();
  for (const entry of readdirSync(dir, { recursive: true, withFileTypes: true })) {
    if (!entry.isFile() || !entry.name.endsWith('.ts')) continue;
    const path = join(entry.parentPath, entry.name);
    files.set(relative(dir, path).split(sep).join('/'), readFileSync(path, 'utf8'));
  }
  return files;
}

/** Runs every check over `srcDir`; returns the problems found, one line each. */
export function checkSource(srcDir: string): string[] {
  const files = readSources(srcDir);
  const graph = importGraph(files);
  const problems = findCycles(graph).map((c) => `import cycle: ${c.join(' -> ')}`);
  for (const edge of importsInto(graph, 'embed'))
    problems.push(`imports the embed page's folder (only its entry may use it): ${edge}`);
  for (const [file, text] of files) {
    const facts = moduleFacts(file, text);
    for (const f of facts.longFunctions)
      problems.push(
        `function over ${MAX_FUNCTION_LINES} lines: ${file}:${f.line} ${f.name} (${f.lines} lines)`,
      );
    for (const f of facts.undocumented)
      problems.push(
        f.lines === 0
          ? `exported function without a JSDoc: ${file}:${f.line} ${f.name}`
          : `exported function's JSDoc is ${f.lines} lines, not one: ${file}:${f.line} ${f.name}`,
      );
  }
  return problems;
}

if (process.argv[1] && normalize(process.argv[1]) === normalize(import.meta.filename)) {
  const problems = checkSource(join(import.meta.dirname, '..', 'src'));
  for (const p of problems) console.error(p);
  if (problems.length > 0) process.exit(1);
  console.log(
    `check-source: no import cycles, nothing outside src/embed/ imports from it, no function over ${MAX_FUNCTION_LINES} lines, one-line JSDoc on every exported function`,
  );
}
