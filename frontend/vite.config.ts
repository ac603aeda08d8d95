import { defineConfig } from "vitest/config";
import react from "@vitejs/plugin-react";

// The API serves the built app from frontend/dist at "/"; in development, Vite proxies the API.
export default defineConfig({
  plugins: [react()],
  build: { outDir: "dist", emptyOutDir: true, sourcemap: false },
  server: {
    host: "127.0.0.1",
    proxy: { "/api": "http://127.0.0.1:8000", "/healthz": "http://127.0.0.1:8000", "/readyz": "http://127.0.0.1:8000" },
  },
  test: { environment: "jsdom", include: ["src/**/*.test.ts", "src/**/*.test.tsx"] },
});
