/** The old path of tests/support/browser.ts, kept so that tests written against it still compile. */
export * from '../support/browser.ts';
