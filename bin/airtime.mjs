#!/usr/bin/env node
// `npx airtime ...`: the command-line tool. The TypeScript sources run through tsx, so the CLI and
// the page share one codebase with no separate build.
import { register } from 'tsx/esm/api';

register();
const { main } = await import('../web/src/cli/main.ts');
process.exitCode = await main(process.argv.slice(2));
