/**
 * The plotly config of every figure the web interface draws. Nothing in it may reach another host: the
 * data shown is suppliers' confidential test data, and plotly.js 4 by default offers "Share chart…",
 * which uploads the figure to Plotly Cloud (``showSendToCloud`` defaults to true, ``plotlyServerURL`` to
 * the cloud). The keys of plotly.js 2/3 (``showLink``, ``showEditInChartStudio``, the
 * ``sendDataToCloud`` / ``editInChartStudio`` buttons) are set too, so a downgrade cannot bring them back;
 * plotly ignores keys it does not know. The server's standalone document uses the same settings
 * (``dmhub.figures.style.PLOTLY_CONFIG``).
 */
export const CLOUD_BUTTONS = ["sendChartToCloud", "sendDataToCloud", "editInChartStudio"] as const;

export const PLOT_CONFIG: Readonly<Record<string, unknown>> = Object.freeze({
  responsive: true,
  displaylogo: false,
  showLink: false,
  showSendToCloud: false,
  showEditInChartStudio: false,
  plotlyServerURL: "",
  // Only geo traces fetch map outlines (the server draws none); plotly refuses an empty value, so a path
  // of this origin that answers 404 instead of its CDN.
  topojsonURL: "/assets/no-topojson/",
  // toImage is replaced by the PNG / SVG buttons beside the plot (ExportImageButtons); selections mean
  // nothing on these figures.
  modeBarButtonsToRemove: [...CLOUD_BUTTONS, "toImage", "select2d", "lasso2d"],
});
