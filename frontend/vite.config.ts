import { defineConfig } from "vitest/config";
import react from "@vitejs/plugin-react";

// The API serves the built app from frontend/dist at "/"; in development, Vite proxies the API.
export default defineConfig({
  plugins: [react()],
  build: {
    outDir: "dist",
    emptyOutDir: true,
    sourcemap: false,
    // plotly.js (≈4.6 MB, 1.4 MB gzipped) is its own chunk, loaded only by the views that draw a plot.
    chunkSizeWarningLimit: 5000,
  },
  server: {
    host: "127.0.0.1",
    proxy: { "/api": "http://127.0.0.1:8000", "/healthz": "http://127.0.0.1:8000", "/readyz": "http://127.0.0.1:8000" },
  },
  // Pure logic runs in Node; a test that needs a DOM says so with `// @vitest-environment jsdom`.
  test: { environment: "node", include: ["src/**/*.test.ts", "src/**/*.test.tsx"] },
});
