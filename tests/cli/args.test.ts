import { describe, expect, it } from 'vitest';
import { MAX_F, MAX_R, parseArgs, type CliOptions } from '../../src/cli/args.ts';

/** The options of a good command line (fails the test on an error). */
function ok(argv: string[]): CliOptions {
  const p = parseArgs(argv);
  if (!p.ok) throw new Error(`unexpected error: ${p.error}`);
  return p.options;
}

/** The error of a bad command line (fails the test when it parses). */
function bad(argv: string[]): string {
  const p = parseArgs(argv);
  if (p.ok) throw new Error(`expected an error for ${JSON.stringify(argv)}`);
  return p.error;
}

describe('parseArgs: good arguments', () => {
  it('defaults to Markdown and the paper axes (no lists, no f)', () => {
    expect(ok([])).toEqual({ json: false, help: false });
  });

  it('reads --json and --help / -h', () => {
    expect(ok(['--json']).json).toBe(true);
    expect(ok(['--help']).help).toBe(true);
    expect(ok(['-h']).help).toBe(true);
  });

  it('lets --help win over anything else, even a bad argument', () => {
    expect(ok(['--r', 'abc', '--help']).help).toBe(true);
  });

  it('accepts both "--r 5,10" and "--r=5,10"', () => {
    expect(ok(['--r', '5,10']).r).toEqual([5, 10]);
    expect(ok(['--r=5,10']).r).toEqual([5, 10]);
  });

  it('reads every list and f, in any order', () => {
    expect(ok(['--f=2.5', '--le', '0,90,180', '--json', '--rho=10,89.9', '--r', '1'])).toEqual({
      json: true,
      help: false,
      rho: [10, 89.9],
      r: [1],
      le: [0, 90, 180],
      f: 2.5,
    });
  });

  it('accepts decimal forms and exponents, and turns -0 into 0', () => {
    expect(ok(['--r', '5,.5,1e2,2.,+3']).r).toEqual([0.5, 2, 3, 5, 100]);
    const f = ok(['--f', '-0']).f;
    expect(Object.is(f, 0)).toBe(true);
  });

  it('sorts every list ascending, whatever order it is given in', () => {
    expect(ok(['--r', '5,10,0.5']).r).toEqual([0.5, 5, 10]);
    expect(ok(['--rho', '80,10,45']).rho).toEqual([10, 45, 80]);
    expect(ok(['--le=180,0,90']).le).toEqual([0, 90, 180]);
  });

  it('accepts the edges of each range', () => {
    expect(ok(['--rho', '0,179.999']).rho).toEqual([0, 179.999]);
    expect(ok(['--le', '0,180']).le).toEqual([0, 180]);
    expect(ok(['--r', `0,${MAX_R}`]).r).toEqual([0, MAX_R]);
    expect(ok(['--f', '0']).f).toBe(0);
    expect(ok(['--f', String(MAX_F)]).f).toBe(MAX_F);
  });

  it('accepts rho ≥ 90 (Table 1 then reports an infinite f)', () => {
    expect(ok(['--rho', '90,120']).rho).toEqual([90, 120]);
  });
});

describe('parseArgs: bad arguments give one line naming the argument and the value', () => {
  it.each([
    [['--r', 'abc'], '--r: "abc" is not a number'],
    [['--r=abc'], '--r: "abc" is not a number'],
    [['--rho', 'NaN'], '--rho: "NaN" is not a number'],
    [['--f', 'Infinity'], '--f: "Infinity" is not a number'],
    [['--f', '0x10'], '--f: "0x10" is not a number'],
    [['--f', '4,5'], '--f: "4,5" is not a number'],
    [['--le', '1e999'], '--le: "1e999" is not a finite number'],
    [['--r', '5,x,10'], '--r: "x" is not a number'],
    [['--r='], '--r: "" is an empty list'],
    [['--le', ' '], '--le: " " is an empty list'],
    [['--r', '5,,10'], '--r: "5,,10" has an empty item'],
    [['--r', '5,'], '--r: "5," has an empty item'],
    [['--rho', '180'], '--rho: "180" is out of range [0, 180)'],
    [['--rho', '-1'], '--rho: "-1" is out of range [0, 180)'],
    [['--le', '180.5'], '--le: "180.5" is out of range [0, 180]'],
    [['--le', '-5'], '--le: "-5" is out of range [0, 180]'],
    [['--r', '10,-1'], `--r: "-1" is out of range [0, ${MAX_R}]`],
    [['--r', '1e7'], `--r: "1e7" is out of range [0, ${MAX_R}]`],
    [['--f', '-4'], `--f: "-4" is out of range [0, ${MAX_F}]`],
    [['--f', '1e4'], `--f: "1e4" is out of range [0, ${MAX_F}]`],
    [['--r'], '--r: missing value'],
    [['--r', '--json'], '--r: missing value'],
    [['--f'], '--f: missing value'],
    [['--r', '5', '--r', '6'], '--r: given more than once'],
    [['--json', '--json'], '--json: given more than once'],
    [['--json=1'], '--json: takes no value, got "1"'],
    [['--foo'], 'unknown argument "--foo" (see --help)'],
    [['--foo=1'], 'unknown argument "--foo=1" (see --help)'],
    [['-r', '5'], 'unknown argument "-r" (see --help)'],
    [['5,10'], 'unknown argument "5,10" (see --help)'],
  ])('%j → %s', (argv, message) => {
    expect(bad(argv)).toBe(message);
  });

  it.each([
    [['--r', ' 5'], '--r: " 5" is not a number (no spaces around a number)'],
    [['--r', '5 '], '--r: "5 " is not a number (no spaces around a number)'],
    [['--r', '5, 10'], '--r: " 10" is not a number (no spaces around a number)'],
    [['--rho', '10 ,20'], '--rho: "10 " is not a number (no spaces around a number)'],
    [['--le=\t90'], '--le: "\\t90" is not a number (no spaces around a number)'],
    [['--f', ' 4'], '--f: " 4" is not a number (no spaces around a number)'],
    [['--f', '4\n'], '--f: "4\\n" is not a number (no spaces around a number)'],
    [['--r', '1 0'], '--r: "1 0" is not a number'],
  ])('whitespace around or inside a number is refused, as for every number: %j', (argv, message) => {
    expect(bad(argv)).toBe(message);
  });

  it('keeps a value with a newline on one line', () => {
    const e = bad(['--r', 'a\nb']);
    expect(e).not.toContain('\n');
    expect(e).toBe('--r: "a\\nb" is not a number');
  });
});
