// What the node test suites that run a real `gridsweep serve` share: a free
// loopback port and the wait until the server answers.
import net from 'node:net';

export const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

export async function free_port() {
  return new Promise((resolve, reject) => {
    const server = net.createServer();
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });
}

// Waits for `route` to answer 2xx, bounded so that a server that never comes
// up fails the run with its own output instead of hanging it; `child` is the
// server's process, when the suite started one.
export async function wait_until_up(base_url, child, route = '/healthz') {
  for (let attempt = 0; attempt < 300; ++attempt) {
    if (child && child.exitCode !== null) throw new Error(`gridsweep serve exited with ${child.exitCode}`);
    try {
      const response = await fetch(`${base_url}${route}`);
      if (response.ok) return;
    } catch {
      // not listening yet
    }
    await sleep(100);
  }
  throw new Error(`gridsweep serve did not answer on ${base_url}`);
}
