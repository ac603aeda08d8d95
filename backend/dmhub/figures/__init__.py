"""The standard plots as plotly figures, built once on the server (ARCHITECTURE convention 10).

Pure functions from science results (or plain arrays) to ``plotly.graph_objects.Figure``; one
definition serves the UI (``Plotly.react`` on :func:`to_json_dict`'s output), the API's ``…/figure``
endpoints, notebooks and the PDF (:func:`export_figure`, SVG through kaleido and a local Chromium).
No web framework and no database here.

Conventions every builder follows:

* a title, axis titles with units (``Frequency [Hz]``, ``PSD [N²/Hz]``), a default size;
* ``layout.meta = {"kind": …, "units": {…}, …}`` naming the figure kind and units (tests and the
  frontend read it); every trace carries ``meta["role"]`` (``"spectrum"``, ``"envelope"``,
  ``"order-line"``, ``"exceedance"`` …);
* verdict colours: pass green, fail red, not assessable grey (:data:`style.VERDICT_COLOURS`);
* decimated on the server (:mod:`dmhub.figures.decimate`): per-bucket maxima for spectra and heatmaps,
  min/max envelopes for long series — no peak is lost and the browser gets thousands of points, not
  millions;
* no external resources (embedded template, no MathJax): the export works offline.
"""

from dmhub.figures.campbell import campbell_figure
from dmhub.figures.compliance import ComplianceAxis, compliance_figure, overall_verdict
from dmhub.figures.decimate import (
    DecimatedHeatmap,
    DecimatedSeries,
    DecimatedSpectrum,
    decimate_heatmap,
    decimate_series,
    decimate_spectrum,
    mask_ranges,
)
from dmhub.figures.envelope import requirement_figure
from dmhub.figures.export import (
    ExportUnavailableError,
    browser_available,
    export_figure,
    export_figures,
    resolve_browser_path,
)
from dmhub.figures.gyro import validity_figure
from dmhub.figures.lines import LineSeries, line_table_figure, stem_figure
from dmhub.figures.serialize import round_decimals, round_significant, to_json_dict
from dmhub.figures.spectrogram import spectrogram_figure, spectrogram_figure_from_arrays
from dmhub.figures.spectrum import EnvelopeLine, spectrum_figure, spectrum_figure_from_arrays
from dmhub.figures.speed_margin import WorstSpeed, margin_vs_speed_figure
from dmhub.figures.statistics import moving_statistics_figure, statistics_figure
from dmhub.figures.style import PLOTLY_CONFIG, VERDICT_COLOURS
from dmhub.figures.timeseries import timeseries_figure
from dmhub.figures.waterfall import (
    nearest_speed_index,
    waterfall_figure,
    waterfall_figure_from_arrays,
    waterfall_speed_figure,
)
from dmhub.figures.waveform import waveform_figure, waveform_fourier_figure

__all__ = [
    "PLOTLY_CONFIG",
    "VERDICT_COLOURS",
    "ComplianceAxis",
    "DecimatedHeatmap",
    "DecimatedSeries",
    "DecimatedSpectrum",
    "EnvelopeLine",
    "ExportUnavailableError",
    "LineSeries",
    "WorstSpeed",
    "browser_available",
    "campbell_figure",
    "compliance_figure",
    "decimate_heatmap",
    "decimate_series",
    "decimate_spectrum",
    "export_figure",
    "export_figures",
    "line_table_figure",
    "margin_vs_speed_figure",
    "mask_ranges",
    "moving_statistics_figure",
    "nearest_speed_index",
    "overall_verdict",
    "requirement_figure",
    "resolve_browser_path",
    "round_decimals",
    "round_significant",
    "spectrogram_figure",
    "spectrogram_figure_from_arrays",
    "spectrum_figure",
    "spectrum_figure_from_arrays",
    "statistics_figure",
    "stem_figure",
    "timeseries_figure",
    "to_json_dict",
    "validity_figure",
    "waterfall_figure",
    "waterfall_figure_from_arrays",
    "waterfall_speed_figure",
    "waveform_figure",
    "waveform_fourier_figure",
]
