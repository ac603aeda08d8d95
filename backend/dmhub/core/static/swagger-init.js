// Starts Swagger UI on /api/docs. A file, not an inline <script>, so the page runs under the app's strict
// Content-Security-Policy (script-src 'self'). The OpenAPI URL comes from the script tag's data attribute.
(function () {
  "use strict";
  var script = document.currentScript;
  var openapiUrl = script.getAttribute("data-openapi-url");
  window.ui = SwaggerUIBundle({
    url: openapiUrl,
    dom_id: "#swagger-ui",
    layout: "BaseLayout",
    deepLinking: true,
    showExtensions: true,
    showCommonExtensions: true,
    // The default validator is an outside service (a badge image from another host): never call it.
    validatorUrl: null,
    presets: [SwaggerUIBundle.presets.apis, SwaggerUIBundle.SwaggerUIStandalonePreset],
  });
})();
