// The service worker: a site opened once keeps working without network. Network first, so a
// reachable server always serves the current build; the cache (named after the build, so an
// update never mixes old and new files) answers when the network does not.
const CACHE = "orthoglide-@BUILD@";
const FILES = [
  "./",
  "index.html",
  "style.css",
  "orthoglide.js",
  "orthoglide_bg.wasm",
  // The WebGPU build, which the page loads where the browser offers a WebGPU adapter. A
  // site opened once keeps both: the next visit may be in a browser that needs the other.
  "orthoglide-webgpu.js",
  "orthoglide-webgpu_bg.wasm",
  "model.md",
  "manifest.webmanifest",
  "icon.svg",
];

self.addEventListener("install", (event) => {
  event.waitUntil(
    caches
      .open(CACHE)
      // Past the HTTP cache: an update must not store an old file under the new build's name.
      .then((cache) => cache.addAll(FILES.map((file) => new Request(file, { cache: "no-store" }))))
      .then(() => self.skipWaiting()),
  );
});

self.addEventListener("activate", (event) => {
  event.waitUntil(
    caches
      .keys()
      .then((names) =>
        Promise.all(
          names
            .filter((name) => name.startsWith("orthoglide-") && name !== CACHE)
            .map((name) => caches.delete(name)),
        ),
      )
      .then(() => self.clients.claim()),
  );
});

self.addEventListener("fetch", (event) => {
  if (event.request.method !== "GET") {
    return;
  }
  event.respondWith(
    fetch(event.request).catch(() =>
      // A shared link's query names a state, not another file.
      caches.match(event.request, { ignoreSearch: true }).then(
        (cached) => cached || Response.error(),
      ),
    ),
  );
});
