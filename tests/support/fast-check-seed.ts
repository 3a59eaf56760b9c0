/**
 * One fast-check seed for every run, so CI is reproducible: a property either holds on these samples or
 * fails every time. FC_SEED=<n> (or FC_SEED=random) explores other samples locally.
 */
import fc from 'fast-check';

const env = process.env.FC_SEED;
if (env !== 'random') fc.configureGlobal({ seed: env ? Number(env) : 20261213 });
