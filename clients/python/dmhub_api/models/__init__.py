"""Contains all the data models used in inputs/outputs"""

from .acquisition import Acquisition
from .air_bearing_axis import AirBearingAxis
from .air_bearing_axis_axis import AirBearingAxisAxis
from .analyses_data_format import AnalysesDataFormat
from .analyses_defaults_equipment_kind import AnalysesDefaultsEquipmentKind
from .analyses_defaults_method_type_0 import AnalysesDefaultsMethodType0
from .analyses_figure_response_analyses_figure import (
    AnalysesFigureResponseAnalysesFigure,
)
from .analyses_figure_view_type_0 import AnalysesFigureViewType0
from .analyses_list_kind_type_0 import AnalysesListKindType0
from .analysis_defaults_read import AnalysisDefaultsRead
from .analysis_defaults_read_averages_item import AnalysisDefaultsReadAveragesItem
from .analysis_defaults_read_equipment_kind import AnalysisDefaultsReadEquipmentKind
from .analysis_defaults_read_method_type_0 import AnalysisDefaultsReadMethodType0
from .analysis_defaults_read_param_bounds import AnalysisDefaultsReadParamBounds
from .analysis_defaults_read_param_bounds_additional_property import (
    AnalysisDefaultsReadParamBoundsAdditionalProperty,
)
from .analysis_defaults_read_param_choices import AnalysisDefaultsReadParamChoices
from .analysis_defaults_read_param_choices_additional_property import (
    AnalysisDefaultsReadParamChoicesAdditionalProperty,
)
from .analysis_defaults_read_param_defaults import AnalysisDefaultsReadParamDefaults
from .analysis_defaults_read_param_defaults_additional_property import (
    AnalysisDefaultsReadParamDefaultsAdditionalProperty,
)
from .analysis_defaults_read_params import AnalysisDefaultsReadParams
from .analysis_defaults_read_window import AnalysisDefaultsReadWindow
from .analysis_defaults_read_windows import AnalysisDefaultsReadWindows
from .analysis_list_item import AnalysisListItem
from .analysis_list_item_kind import AnalysisListItemKind
from .analysis_page import AnalysisPage
from .analysis_read import AnalysisRead
from .analysis_read_kind import AnalysisReadKind
from .analysis_read_params import AnalysisReadParams
from .analysis_read_resolved import AnalysisReadResolved
from .analysis_read_summary import AnalysisReadSummary
from .analysis_read_tables import AnalysisReadTables
from .anchor_in import AnchorIn
from .anchor_in_figure_type_0 import AnchorInFigureType0
from .anchor_in_kind import AnchorInKind
from .anchor_read import AnchorRead
from .anchor_read_figure_type_0 import AnchorReadFigureType0
from .anchor_read_kind import AnchorReadKind
from .approval_preflight import ApprovalPreflight
from .approval_preflight_verdict_type_0 import ApprovalPreflightVerdictType0
from .approved_version_page import ApprovedVersionPage
from .approved_version_read import ApprovedVersionRead
from .approved_version_read_item import ApprovedVersionReadItem
from .approved_version_read_kinds_item import ApprovedVersionReadKindsItem
from .approved_version_read_provenance import ApprovedVersionReadProvenance
from .approved_version_read_state import ApprovedVersionReadState
from .approved_version_read_variation_type_0 import ApprovedVersionReadVariationType0
from .attachment_page import AttachmentPage
from .attachment_read import AttachmentRead
from .attempt_read import AttemptRead
from .audit_event_read import AuditEventRead
from .audit_event_read_details import AuditEventReadDetails
from .audit_page import AuditPage
from .axis_diff import AxisDiff
from .axis_diff_status import AxisDiffStatus
from .axis_envelope_read import AxisEnvelopeRead
from .axis_envelope_read_quantity import AxisEnvelopeReadQuantity
from .bearing import Bearing
from .bearing_frequencies_read import BearingFrequenciesRead
from .bearing_frequencies_read_rotating_ring import BearingFrequenciesReadRotatingRing
from .bearing_line_read import BearingLineRead
from .bearing_rotating_ring import BearingRotatingRing
from .budget_analyse_job_create import BudgetAnalyseJobCreate
from .budget_params import BudgetParams
from .budget_params_coupling import BudgetParamsCoupling
from .budget_params_summation import BudgetParamsSummation
from .budget_result_page import BudgetResultPage
from .budget_result_read import BudgetResultRead
from .budget_result_read_inputs_item import BudgetResultReadInputsItem
from .budget_result_read_params import BudgetResultReadParams
from .budget_result_read_summary import BudgetResultReadSummary
from .budget_results_data_format import BudgetResultsDataFormat
from .budget_results_figure_contributions_response_budget_results_figure_contributions import (
    BudgetResultsFigureContributionsResponseBudgetResultsFigureContributions,
)
from .budget_results_figure_cumulative_response_budget_results_figure_cumulative import (
    BudgetResultsFigureCumulativeResponseBudgetResultsFigureCumulative,
)
from .budget_results_figure_sweep_response_budget_results_figure_sweep import (
    BudgetResultsFigureSweepResponseBudgetResultsFigureSweep,
)
from .budget_transfer_functions_create_body import BudgetTransferFunctionsCreateBody
from .campaign_create import CampaignCreate
from .campaign_create_method import CampaignCreateMethod
from .campaign_page import CampaignPage
from .campaign_read import CampaignRead
from .campaign_read_method import CampaignReadMethod
from .campaign_setup import CampaignSetup
from .campaign_update import CampaignUpdate
from .campaign_update_method_type_0 import CampaignUpdateMethodType0
from .campbell_crossing_read import CampbellCrossingRead
from .campbell_crossing_read_branch import CampbellCrossingReadBranch
from .campbell_read import CampbellRead
from .campbell_read_figure_type_0 import CampbellReadFigureType0
from .campbell_request import CampbellRequest
from .campbell_request_speed_unit import CampbellRequestSpeedUnit
from .channel_mapping_in import ChannelMappingIn
from .channel_mapping_in_axis_type_0 import ChannelMappingInAxisType0
from .channel_read import ChannelRead
from .channel_sensitivity import ChannelSensitivity
from .comment_create import CommentCreate
from .comment_update import CommentUpdate
from .complex_matrices import ComplexMatrices
from .complex_matrices_read import ComplexMatricesRead
from .complex_read import ComplexRead
from .complex_vectors import ComplexVectors
from .compliance_figure_get_response_compliance_figure_get import (
    ComplianceFigureGetResponseComplianceFigureGet,
)
from .compliance_job_create import ComplianceJobCreate
from .compliance_list_item import ComplianceListItem
from .compliance_list_item_verdict import ComplianceListItemVerdict
from .compliance_page import CompliancePage
from .compliance_params import ComplianceParams
from .compliance_params_channel_axes import ComplianceParamsChannelAxes
from .compliance_params_measured_quantity import ComplianceParamsMeasuredQuantity
from .compliance_read import ComplianceRead
from .compliance_read_inputs_item import ComplianceReadInputsItem
from .compliance_read_params import ComplianceReadParams
from .compliance_read_requirement import ComplianceReadRequirement
from .compliance_read_summary import ComplianceReadSummary
from .compliance_read_verdict import ComplianceReadVerdict
from .compliance_row import ComplianceRow
from .compliance_row_verdict import ComplianceRowVerdict
from .compliance_speed_figure_response_compliance_speed_figure import (
    ComplianceSpeedFigureResponseComplianceSpeedFigure,
)
from .compliance_speed_sweep_format import ComplianceSpeedSweepFormat
from .compliance_table_format import ComplianceTableFormat
from .conditions import Conditions
from .continuous_spectrum_body import ContinuousSpectrumBody
from .continuous_spectrum_body_form import ContinuousSpectrumBodyForm
from .continuous_spectrum_body_interpolation import ContinuousSpectrumBodyInterpolation
from .continuous_spectrum_body_variation_type_0 import (
    ContinuousSpectrumBodyVariationType0,
)
from .continuous_spectrum_sent import ContinuousSpectrumSent
from .continuous_spectrum_sent_form import ContinuousSpectrumSentForm
from .continuous_spectrum_sent_interpolation import ContinuousSpectrumSentInterpolation
from .continuous_spectrum_sent_variation_type_0 import (
    ContinuousSpectrumSentVariationType0,
)
from .coupled_response_read import CoupledResponseRead
from .coupled_response_request import CoupledResponseRequest
from .cross_spectra_summary import CrossSpectraSummary
from .cryocooler_pair_model_body import CryocoolerPairModelBody
from .cryocooler_pair_model_body_method import CryocoolerPairModelBodyMethod
from .cryocooler_pair_model_sent import CryocoolerPairModelSent
from .cryocooler_pair_model_sent_method import CryocoolerPairModelSentMethod
from .cryocooler_properties import CryocoolerProperties
from .cryocooler_properties_drive_axis import CryocoolerPropertiesDriveAxis
from .cryocooler_properties_unit import CryocoolerPropertiesUnit
from .cryocooler_read import CryocoolerRead
from .cryocooler_read_closed_form import CryocoolerReadClosedForm
from .cryocooler_read_representation import CryocoolerReadRepresentation
from .cryocooler_request import CryocoolerRequest
from .cryocooler_request_method import CryocoolerRequestMethod
from .decimated_read import DecimatedRead
from .design_read import DesignRead
from .design_request import DesignRequest
from .diff_line_read import DiffLineRead
from .disturbance_model_document import DisturbanceModelDocument
from .disturbance_model_document_cross_spectra_type_0 import (
    DisturbanceModelDocumentCrossSpectraType0,
)
from .disturbance_model_document_phases_type_0_item import (
    DisturbanceModelDocumentPhasesType0Item,
)
from .disturbance_model_document_provenance_type_0 import (
    DisturbanceModelDocumentProvenanceType0,
)
from .disturbance_model_document_units_type_0 import DisturbanceModelDocumentUnitsType0
from .disturbance_model_document_variation_type_0 import (
    DisturbanceModelDocumentVariationType0,
)
from .disturbance_model_document_version_type_0 import (
    DisturbanceModelDocumentVersionType0,
)
from .document_model_info import DocumentModelInfo
from .document_read import DocumentRead
from .document_read_source import DocumentReadSource
from .document_sections import DocumentSections
from .document_write import DocumentWrite
from .documents_attachments_create_body import DocumentsAttachmentsCreateBody
from .documents_attachments_create_body_kind import DocumentsAttachmentsCreateBodyKind
from .documents_render_format import DocumentsRenderFormat
from .drive_properties import DriveProperties
from .dynamic_mass_mode_read import DynamicMassModeRead
from .dynamic_mass_read import DynamicMassRead
from .dynamic_mass_read_dof_item import DynamicMassReadDofItem
from .dynamic_mass_read_role import DynamicMassReadRole
from .dynamic_mass_request import DynamicMassRequest
from .dynamic_mass_request_dof_type_0_item import DynamicMassRequestDofType0Item
from .dynamic_mass_request_role import DynamicMassRequestRole
from .dynamics_bearing_frequencies_rotating_ring_type_0 import (
    DynamicsBearingFrequenciesRotatingRingType0,
)
from .dynamics_dynamic_mass_format import DynamicsDynamicMassFormat
from .dynamics_evaluate_job_create import DynamicsEvaluateJobCreate
from .dynamics_evaluate_params import DynamicsEvaluateParams
from .dynamics_evaluate_params_line_quantity import DynamicsEvaluateParamsLineQuantity
from .dynamics_evaluate_params_outputs_item import DynamicsEvaluateParamsOutputsItem
from .dynamics_evaluate_params_representation_type_0 import (
    DynamicsEvaluateParamsRepresentationType0,
)
from .dynamics_evaluate_params_spectrum_quantity import (
    DynamicsEvaluateParamsSpectrumQuantity,
)
from .dynamics_result_list_item import DynamicsResultListItem
from .dynamics_result_list_item_kind import DynamicsResultListItemKind
from .dynamics_result_page import DynamicsResultPage
from .dynamics_result_read import DynamicsResultRead
from .dynamics_result_read_kind import DynamicsResultReadKind
from .dynamics_result_read_params import DynamicsResultReadParams
from .dynamics_result_read_resolved import DynamicsResultReadResolved
from .dynamics_result_read_summary import DynamicsResultReadSummary
from .dynamics_result_read_tables import DynamicsResultReadTables
from .dynamics_results_data_format import DynamicsResultsDataFormat
from .dynamics_results_figure_response_dynamics_results_figure import (
    DynamicsResultsFigureResponseDynamicsResultsFigure,
)
from .dynamics_results_figure_view_type_0 import DynamicsResultsFigureViewType0
from .dynamics_results_lines_quantity import DynamicsResultsLinesQuantity
from .dynamics_results_list_kind_type_0 import DynamicsResultsListKindType0
from .envelope_evaluation import EnvelopeEvaluation
from .envelope_evaluation_figure_type_0 import EnvelopeEvaluationFigureType0
from .envelope_preview import EnvelopePreview
from .envelope_preview_lines_item import EnvelopePreviewLinesItem
from .envelope_preview_scale import EnvelopePreviewScale
from .equipment_create import EquipmentCreate
from .equipment_create_build import EquipmentCreateBuild
from .equipment_create_kind import EquipmentCreateKind
from .equipment_page import EquipmentPage
from .equipment_read import EquipmentRead
from .equipment_read_build import EquipmentReadBuild
from .equipment_read_kind import EquipmentReadKind
from .equipment_update import EquipmentUpdate
from .equipment_update_build_type_0 import EquipmentUpdateBuildType0
from .etg_parameters_body import EtgParametersBody
from .euler_angles import EulerAngles
from .euler_angles_order import EulerAnglesOrder
from .evaluate_read import EvaluateRead
from .evaluate_request import EvaluateRequest
from .evaluate_request_output import EvaluateRequestOutput
from .evaluate_request_quantity_type_0 import EvaluateRequestQuantityType0
from .evaluate_request_representation import EvaluateRequestRepresentation
from .evaluated_axis import EvaluatedAxis
from .evaluated_axis_basis import EvaluatedAxisBasis
from .evaluated_axis_quantity import EvaluatedAxisQuantity
from .evaluation_output import EvaluationOutput
from .evaluation_output_quantity import EvaluationOutputQuantity
from .evaluation_output_unit import EvaluationOutputUnit
from .evaluation_point_create import EvaluationPointCreate
from .evaluation_point_page import EvaluationPointPage
from .evaluation_point_read import EvaluationPointRead
from .evaluation_point_update import EvaluationPointUpdate
from .exported_conditions import ExportedConditions
from .exported_conditions_units_type_0 import ExportedConditionsUnitsType0
from .exported_document import ExportedDocument
from .exported_document_conditions import ExportedDocumentConditions
from .exported_document_cross_spectra_type_0 import ExportedDocumentCrossSpectraType0
from .exported_document_model import ExportedDocumentModel
from .exported_document_phases_item import ExportedDocumentPhasesItem
from .exported_document_provenance import ExportedDocumentProvenance
from .exported_document_units import ExportedDocumentUnits
from .exported_document_variation_type_0 import ExportedDocumentVariationType0
from .exported_document_version import ExportedDocumentVersion
from .field_change import FieldChange
from .field_definition import FieldDefinition
from .fourier_series_body import FourierSeriesBody
from .fourier_series_sent import FourierSeriesSent
from .gyro_properties import GyroProperties
from .gyro_sum_request import GyroSumRequest
from .gyro_validity_job_create import GyroValidityJobCreate
from .gyro_validity_params import GyroValidityParams
from .gyro_validity_params_case_angles import GyroValidityParamsCaseAngles
from .gyro_validity_params_method import GyroValidityParamsMethod
from .gyro_validity_params_reference import GyroValidityParamsReference
from .gyro_validity_params_start import GyroValidityParamsStart
from .harmonic_model_body import HarmonicModelBody
from .harmonic_model_body_speed_unit import HarmonicModelBodySpeedUnit
from .harmonic_model_sent import HarmonicModelSent
from .harmonic_model_sent_speed_unit import HarmonicModelSentSpeedUnit
from .history_event_read import HistoryEventRead
from .history_event_read_details import HistoryEventReadDetails
from .history_page import HistoryPage
from .ideal_waveform_model_body import IdealWaveformModelBody
from .ideal_waveform_model_body_output import IdealWaveformModelBodyOutput
from .ideal_waveform_model_body_shape import IdealWaveformModelBodyShape
from .ideal_waveform_model_sent import IdealWaveformModelSent
from .ideal_waveform_model_sent_output import IdealWaveformModelSentOutput
from .ideal_waveform_model_sent_shape import IdealWaveformModelSentShape
from .inbox_item import InboxItem
from .inbox_read import InboxRead
from .ingest_options import IngestOptions
from .input_read import InputRead
from .installation_create import InstallationCreate
from .installation_page import InstallationPage
from .installation_read import InstallationRead
from .installation_update import InstallationUpdate
from .interface_frame import InterfaceFrame
from .interface_request import InterfaceRequest
from .interface_request_method import InterfaceRequestMethod
from .isolated_gyro_lines_body import IsolatedGyroLinesBody
from .isolated_gyro_lines_sent import IsolatedGyroLinesSent
from .isolator import Isolator
from .isolator_identify_read import IsolatorIdentifyRead
from .isolator_identify_read_kind import IsolatorIdentifyReadKind
from .isolator_identify_read_method import IsolatorIdentifyReadMethod
from .isolator_identify_request import IsolatorIdentifyRequest
from .isolator_identify_request_method import IsolatorIdentifyRequestMethod
from .isolator_line import IsolatorLine
from .isolator_read import IsolatorRead
from .isolator_read_gyro_sum_type_0 import IsolatorReadGyroSumType0
from .isolator_read_lines_item import IsolatorReadLinesItem
from .isolator_request import IsolatorRequest
from .isolator_request_spacing import IsolatorRequestSpacing
from .jig_correction_page import JigCorrectionPage
from .jig_correction_read import JigCorrectionRead
from .jig_correction_read_provenance import JigCorrectionReadProvenance
from .jig_correction_read_summary import JigCorrectionReadSummary
from .jig_excitation import JigExcitation
from .jig_excitation_axis import JigExcitationAxis
from .jig_params import JigParams
from .jig_params_correction import JigParamsCorrection
from .job_kind_page import JobKindPage
from .job_kind_read import JobKindRead
from .job_kind_read_params_schema import JobKindReadParamsSchema
from .job_links import JobLinks
from .job_links_result import JobLinksResult
from .job_page import JobPage
from .job_read import JobRead
from .job_read_params import JobReadParams
from .job_read_result_type_0 import JobReadResultType0
from .job_status import JobStatus
from .job_status_read import JobStatusRead
from .join_read import JoinRead
from .kistler_geometry import KistlerGeometry
from .line_change import LineChange
from .line_envelope_read import LineEnvelopeRead
from .line_read import LineRead
from .line_spectrum_body import LineSpectrumBody
from .line_spectrum_body_amplitude_meaning import LineSpectrumBodyAmplitudeMeaning
from .line_spectrum_body_variation_type_0 import LineSpectrumBodyVariationType0
from .line_spectrum_sent import LineSpectrumSent
from .line_spectrum_sent_amplitude_meaning import LineSpectrumSentAmplitudeMeaning
from .line_spectrum_sent_variation_type_0 import LineSpectrumSentVariationType0
from .line_summary import LineSummary
from .line_summary_band_hz import LineSummaryBandHz
from .line_summary_continuous import LineSummaryContinuous
from .line_summary_quantities import LineSummaryQuantities
from .lines_build import LinesBuild
from .lines_build_axis_names import LinesBuildAxisNames
from .lines_build_missing import LinesBuildMissing
from .lines_diff import LinesDiff
from .lines_job_create import LinesJobCreate
from .lines_params import LinesParams
from .lines_params_average import LinesParamsAverage
from .lines_params_floor_estimator import LinesParamsFloorEstimator
from .lines_params_method import LinesParamsMethod
from .lines_params_refine import LinesParamsRefine
from .lines_params_window_type_0 import LinesParamsWindowType0
from .lines_read import LinesRead
from .liveness import Liveness
from .loss_torque_read import LossTorqueRead
from .loss_torque_read_i_zz_source import LossTorqueReadIZzSource
from .loss_torque_request import LossTorqueRequest
from .mass_properties import MassProperties
from .mass_properties_inertia_about import MassPropertiesInertiaAbout
from .me_read import MeRead
from .me_update import MeUpdate
from .measured_waveform_body import MeasuredWaveformBody
from .measured_waveform_sent import MeasuredWaveformSent
from .measurements_recordings_figure_response_measurements_recordings_figure import (
    MeasurementsRecordingsFigureResponseMeasurementsRecordingsFigure,
)
from .member_organisation import MemberOrganisation
from .member_user import MemberUser
from .membership_create import MembershipCreate
from .membership_page import MembershipPage
from .membership_read import MembershipRead
from .membership_update import MembershipUpdate
from .missing_item import MissingItem
from .mode_body import ModeBody
from .model_create import ModelCreate
from .model_create_item import ModelCreateItem
from .model_page import ModelPage
from .model_read import ModelRead
from .model_read_item import ModelReadItem
from .model_read_latest_state_type_0 import ModelReadLatestStateType0
from .model_update import ModelUpdate
from .models_list_requirement_item_type_0 import ModelsListRequirementItemType0
from .models_list_state_type_0 import ModelsListStateType0
from .models_versions_export_format import ModelsVersionsExportFormat
from .models_versions_export_table import ModelsVersionsExportTable
from .models_versions_figure_quantity import ModelsVersionsFigureQuantity
from .models_versions_figure_response_models_versions_figure import (
    ModelsVersionsFigureResponseModelsVersionsFigure,
)
from .models_versions_spectrum_quantity import ModelsVersionsSpectrumQuantity
from .models_versions_speed_figure_colour_scale import (
    ModelsVersionsSpeedFigureColourScale,
)
from .models_versions_speed_figure_response_models_versions_speed_figure import (
    ModelsVersionsSpeedFigureResponseModelsVersionsSpeedFigure,
)
from .models_versions_time_series_figure_response_models_versions_time_series_figure import (
    ModelsVersionsTimeSeriesFigureResponseModelsVersionsTimeSeriesFigure,
)
from .my_membership import MyMembership
from .operating_condition import OperatingCondition
from .operating_condition_direction_type_0 import OperatingConditionDirectionType0
from .operating_condition_environment_phase import OperatingConditionEnvironmentPhase
from .operating_condition_mode import OperatingConditionMode
from .organisation_create import OrganisationCreate
from .organisation_kind import OrganisationKind
from .organisation_page import OrganisationPage
from .organisation_read import OrganisationRead
from .organisation_update import OrganisationUpdate
from .other_properties import OtherProperties
from .param_bounds import ParamBounds
from .password_change import PasswordChange
from .preview_channel import PreviewChannel
from .preview_read import PreviewRead
from .problem import Problem
from .problem_errors_item import ProblemErrorsItem
from .project_create import ProjectCreate
from .project_page import ProjectPage
from .project_read import ProjectRead
from .project_update import ProjectUpdate
from .readiness import Readiness
from .readiness_check import ReadinessCheck
from .readiness_status import ReadinessStatus
from .recording_page import RecordingPage
from .recording_read import RecordingRead
from .recording_read_kind import RecordingReadKind
from .recording_read_metadata import RecordingReadMetadata
from .recording_read_provenance import RecordingReadProvenance
from .rendered_document import RenderedDocument
from .rendered_document_figures import RenderedDocumentFigures
from .rendered_document_figures_additional_property import (
    RenderedDocumentFiguresAdditionalProperty,
)
from .requirement_set_create import RequirementSetCreate
from .requirement_set_create_item import RequirementSetCreateItem
from .requirement_set_create_lines_item import RequirementSetCreateLinesItem
from .requirement_set_page import RequirementSetPage
from .requirement_set_read import RequirementSetRead
from .requirement_set_read_item import RequirementSetReadItem
from .requirement_set_read_lines_item import RequirementSetReadLinesItem
from .requirement_set_update import RequirementSetUpdate
from .requirement_set_update_lines_type_0_item import RequirementSetUpdateLinesType0Item
from .requirements_envelope_scale import RequirementsEnvelopeScale
from .requirements_list_item_type_0 import RequirementsListItemType0
from .resolved_version import ResolvedVersion
from .review_comment_read import ReviewCommentRead
from .review_thread_page import ReviewThreadPage
from .review_thread_read import ReviewThreadRead
from .reviews_approved_models_item_type_0 import ReviewsApprovedModelsItemType0
from .reviews_diff_figure_response_reviews_diff_figure import (
    ReviewsDiffFigureResponseReviewsDiffFigure,
)
from .role import Role
from .run_create import RunCreate
from .run_create_role import RunCreateRole
from .run_page import RunPage
from .run_read import RunRead
from .run_read_role import RunReadRole
from .run_update import RunUpdate
from .scenario_create import ScenarioCreate
from .scenario_entry import ScenarioEntry
from .scenario_page import ScenarioPage
from .scenario_read import ScenarioRead
from .scenario_update import ScenarioUpdate
from .section_diff import SectionDiff
from .sensitivity import Sensitivity
from .sensitivity_axis import SensitivityAxis
from .sensitivity_unit import SensitivityUnit
from .series_read import SeriesRead
from .session_read import SessionRead
from .sign_in_request import SignInRequest
from .sine_series_body import SineSeriesBody
from .sine_series_sent import SineSeriesSent
from .spectrogram_job_create import SpectrogramJobCreate
from .spectrogram_params import SpectrogramParams
from .spectrogram_params_average import SpectrogramParamsAverage
from .spectrogram_params_window_type_0 import SpectrogramParamsWindowType0
from .spectrum_build import SpectrumBuild
from .spectrum_build_axis_names import SpectrumBuildAxisNames
from .spectrum_build_quantity import SpectrumBuildQuantity
from .spectrum_evaluation import SpectrumEvaluation
from .spectrum_job_create import SpectrumJobCreate
from .spectrum_params import SpectrumParams
from .spectrum_params_average import SpectrumParamsAverage
from .spectrum_params_jig_correction_type_0 import SpectrumParamsJigCorrectionType0
from .spectrum_params_window_type_0 import SpectrumParamsWindowType0
from .spectrum_read import SpectrumRead
from .spectrum_summary import SpectrumSummary
from .spectrum_summary_amplitude_scaling_type_0 import (
    SpectrumSummaryAmplitudeScalingType0,
)
from .spectrum_summary_kind import SpectrumSummaryKind
from .speed_spectrum_body import SpeedSpectrumBody
from .speed_spectrum_body_form import SpeedSpectrumBodyForm
from .speed_spectrum_body_variation_type_0 import SpeedSpectrumBodyVariationType0
from .speed_spectrum_sent import SpeedSpectrumSent
from .speed_spectrum_sent_form import SpeedSpectrumSentForm
from .speed_spectrum_sent_variation_type_0 import SpeedSpectrumSentVariationType0
from .speed_sweep_row import SpeedSweepRow
from .speed_sweep_row_axis_margin_db import SpeedSweepRowAxisMarginDb
from .stability_requirement import StabilityRequirement
from .stability_requirement_metric import StabilityRequirementMetric
from .static_mass_read import StaticMassRead
from .statistics_build import StatisticsBuild
from .statistics_build_axis_names import StatisticsBuildAxisNames
from .statistics_job_create import StatisticsJobCreate
from .statistics_model_body import StatisticsModelBody
from .statistics_model_body_sigma_form import StatisticsModelBodySigmaForm
from .statistics_model_sent import StatisticsModelSent
from .statistics_model_sent_sigma_form import StatisticsModelSentSigmaForm
from .statistics_params import StatisticsParams
from .statistics_params_sigma_form import StatisticsParamsSigmaForm
from .statistics_params_spike_method import StatisticsParamsSpikeMethod
from .statistics_params_spike_scope import StatisticsParamsSpikeScope
from .stepper_drive_model_body import StepperDriveModelBody
from .stepper_drive_model_body_direction import StepperDriveModelBodyDirection
from .stepper_drive_model_body_motor_model import StepperDriveModelBodyMotorModel
from .stepper_drive_model_sent import StepperDriveModelSent
from .stepper_drive_model_sent_direction import StepperDriveModelSentDirection
from .stepper_drive_model_sent_motor_model import StepperDriveModelSentMotorModel
from .stepper_read import StepperRead
from .stepper_read_representation import StepperReadRepresentation
from .stepper_request import StepperRequest
from .stepper_request_direction import StepperRequestDirection
from .stepper_request_motor_model import StepperRequestMotorModel
from .time_series_axis import TimeSeriesAxis
from .time_series_evaluation import TimeSeriesEvaluation
from .token_create import TokenCreate
from .token_created import TokenCreated
from .token_page import TokenPage
from .token_read import TokenRead
from .token_scope import TokenScope
from .transfer_function_page import TransferFunctionPage
from .transfer_function_read import TransferFunctionRead
from .transfer_job_create import TransferJobCreate
from .transfer_params import TransferParams
from .transfer_params_average import TransferParamsAverage
from .transfer_params_window_type_0 import TransferParamsWindowType0
from .transition_page import TransitionPage
from .transition_read import TransitionRead
from .transition_read_details import TransitionReadDetails
from .transition_request import TransitionRequest
from .transition_request_action import TransitionRequestAction
from .upload_create import UploadCreate
from .upload_page import UploadPage
from .upload_read import UploadRead
from .upload_read_inspection_type_0 import UploadReadInspectionType0
from .upload_read_state import UploadReadState
from .user_create import UserCreate
from .user_page import UserPage
from .user_read import UserRead
from .user_ref import UserRef
from .user_update import UserUpdate
from .variation_input import VariationInput
from .variation_read import VariationRead
from .variation_read_quantity import VariationReadQuantity
from .variation_read_record import VariationReadRecord
from .variation_read_unmatched_item import VariationReadUnmatchedItem
from .variation_request import VariationRequest
from .variation_request_basis import VariationRequestBasis
from .variation_request_missing import VariationRequestMissing
from .variation_request_quantity import VariationRequestQuantity
from .variation_spec import VariationSpec
from .variation_spec_method import VariationSpecMethod
from .variation_spec_nominal_type_0 import VariationSpecNominalType0
from .verdict_read import VerdictRead
from .verdict_read_verdict import VerdictReadVerdict
from .version_create import VersionCreate
from .version_create_variation_type_0 import VersionCreateVariationType0
from .version_diff import VersionDiff
from .version_read import VersionRead
from .version_read_kinds_item import VersionReadKindsItem
from .version_read_provenance import VersionReadProvenance
from .version_read_state import VersionReadState
from .version_read_variation_type_0 import VersionReadVariationType0
from .version_ref import VersionRef
from .version_summary import VersionSummary
from .version_summary_kinds_item import VersionSummaryKindsItem
from .version_summary_page import VersionSummaryPage
from .version_summary_state import VersionSummaryState
from .waterfall_build import WaterfallBuild
from .waterfall_build_axis_names import WaterfallBuildAxisNames
from .waterfall_build_mode import WaterfallBuildMode
from .waterfall_build_quantity import WaterfallBuildQuantity
from .waterfall_job_create import WaterfallJobCreate
from .waterfall_params import WaterfallParams
from .waterfall_params_average import WaterfallParamsAverage
from .waterfall_params_window_type_0 import WaterfallParamsWindowType0
from .wheel_analytical_model_body import WheelAnalyticalModelBody
from .wheel_analytical_model_body_sense import WheelAnalyticalModelBodySense
from .wheel_analytical_model_body_speed_unit import WheelAnalyticalModelBodySpeedUnit
from .wheel_analytical_model_body_transmitted import WheelAnalyticalModelBodyTransmitted
from .wheel_analytical_model_sent import WheelAnalyticalModelSent
from .wheel_analytical_model_sent_sense import WheelAnalyticalModelSentSense
from .wheel_analytical_model_sent_speed_unit import WheelAnalyticalModelSentSpeedUnit
from .wheel_analytical_model_sent_transmitted import WheelAnalyticalModelSentTransmitted
from .wheel_fit_job_create import WheelFitJobCreate
from .wheel_fit_params import WheelFitParams
from .wheel_fit_params_average import WheelFitParamsAverage
from .wheel_fit_params_mode_gain import WheelFitParamsModeGain
from .wheel_fit_params_mode_model import WheelFitParamsModeModel
from .wheel_fit_params_window_type_0 import WheelFitParamsWindowType0
from .wheel_properties import WheelProperties
from .wheel_structure_body import WheelStructureBody
from .whirl_read import WhirlRead
from .whirl_request import WhirlRequest
from .zero_crossing_read import ZeroCrossingRead
from .zero_crossing_read_speed_unit import ZeroCrossingReadSpeedUnit
from .zero_crossing_request import ZeroCrossingRequest
from .zero_crossing_request_speed_unit_type_0 import ZeroCrossingRequestSpeedUnitType0

__all__ = (
    "Acquisition",
    "AirBearingAxis",
    "AirBearingAxisAxis",
    "AnalysesDataFormat",
    "AnalysesDefaultsEquipmentKind",
    "AnalysesDefaultsMethodType0",
    "AnalysesFigureResponseAnalysesFigure",
    "AnalysesFigureViewType0",
    "AnalysesListKindType0",
    "AnalysisDefaultsRead",
    "AnalysisDefaultsReadAveragesItem",
    "AnalysisDefaultsReadEquipmentKind",
    "AnalysisDefaultsReadMethodType0",
    "AnalysisDefaultsReadParamBounds",
    "AnalysisDefaultsReadParamBoundsAdditionalProperty",
    "AnalysisDefaultsReadParamChoices",
    "AnalysisDefaultsReadParamChoicesAdditionalProperty",
    "AnalysisDefaultsReadParamDefaults",
    "AnalysisDefaultsReadParamDefaultsAdditionalProperty",
    "AnalysisDefaultsReadParams",
    "AnalysisDefaultsReadWindow",
    "AnalysisDefaultsReadWindows",
    "AnalysisListItem",
    "AnalysisListItemKind",
    "AnalysisPage",
    "AnalysisRead",
    "AnalysisReadKind",
    "AnalysisReadParams",
    "AnalysisReadResolved",
    "AnalysisReadSummary",
    "AnalysisReadTables",
    "AnchorIn",
    "AnchorInFigureType0",
    "AnchorInKind",
    "AnchorRead",
    "AnchorReadFigureType0",
    "AnchorReadKind",
    "ApprovalPreflight",
    "ApprovalPreflightVerdictType0",
    "ApprovedVersionPage",
    "ApprovedVersionRead",
    "ApprovedVersionReadItem",
    "ApprovedVersionReadKindsItem",
    "ApprovedVersionReadProvenance",
    "ApprovedVersionReadState",
    "ApprovedVersionReadVariationType0",
    "AttachmentPage",
    "AttachmentRead",
    "AttemptRead",
    "AuditEventRead",
    "AuditEventReadDetails",
    "AuditPage",
    "AxisDiff",
    "AxisDiffStatus",
    "AxisEnvelopeRead",
    "AxisEnvelopeReadQuantity",
    "Bearing",
    "BearingFrequenciesRead",
    "BearingFrequenciesReadRotatingRing",
    "BearingLineRead",
    "BearingRotatingRing",
    "BudgetAnalyseJobCreate",
    "BudgetParams",
    "BudgetParamsCoupling",
    "BudgetParamsSummation",
    "BudgetResultPage",
    "BudgetResultRead",
    "BudgetResultReadInputsItem",
    "BudgetResultReadParams",
    "BudgetResultReadSummary",
    "BudgetResultsDataFormat",
    "BudgetResultsFigureContributionsResponseBudgetResultsFigureContributions",
    "BudgetResultsFigureCumulativeResponseBudgetResultsFigureCumulative",
    "BudgetResultsFigureSweepResponseBudgetResultsFigureSweep",
    "BudgetTransferFunctionsCreateBody",
    "CampaignCreate",
    "CampaignCreateMethod",
    "CampaignPage",
    "CampaignRead",
    "CampaignReadMethod",
    "CampaignSetup",
    "CampaignUpdate",
    "CampaignUpdateMethodType0",
    "CampbellCrossingRead",
    "CampbellCrossingReadBranch",
    "CampbellRead",
    "CampbellReadFigureType0",
    "CampbellRequest",
    "CampbellRequestSpeedUnit",
    "ChannelMappingIn",
    "ChannelMappingInAxisType0",
    "ChannelRead",
    "ChannelSensitivity",
    "CommentCreate",
    "CommentUpdate",
    "ComplexMatrices",
    "ComplexMatricesRead",
    "ComplexRead",
    "ComplexVectors",
    "ComplianceFigureGetResponseComplianceFigureGet",
    "ComplianceJobCreate",
    "ComplianceListItem",
    "ComplianceListItemVerdict",
    "CompliancePage",
    "ComplianceParams",
    "ComplianceParamsChannelAxes",
    "ComplianceParamsMeasuredQuantity",
    "ComplianceRead",
    "ComplianceReadInputsItem",
    "ComplianceReadParams",
    "ComplianceReadRequirement",
    "ComplianceReadSummary",
    "ComplianceReadVerdict",
    "ComplianceRow",
    "ComplianceRowVerdict",
    "ComplianceSpeedFigureResponseComplianceSpeedFigure",
    "ComplianceSpeedSweepFormat",
    "ComplianceTableFormat",
    "Conditions",
    "ContinuousSpectrumBody",
    "ContinuousSpectrumBodyForm",
    "ContinuousSpectrumBodyInterpolation",
    "ContinuousSpectrumBodyVariationType0",
    "ContinuousSpectrumSent",
    "ContinuousSpectrumSentForm",
    "ContinuousSpectrumSentInterpolation",
    "ContinuousSpectrumSentVariationType0",
    "CoupledResponseRead",
    "CoupledResponseRequest",
    "CrossSpectraSummary",
    "CryocoolerPairModelBody",
    "CryocoolerPairModelBodyMethod",
    "CryocoolerPairModelSent",
    "CryocoolerPairModelSentMethod",
    "CryocoolerProperties",
    "CryocoolerPropertiesDriveAxis",
    "CryocoolerPropertiesUnit",
    "CryocoolerRead",
    "CryocoolerReadClosedForm",
    "CryocoolerReadRepresentation",
    "CryocoolerRequest",
    "CryocoolerRequestMethod",
    "DecimatedRead",
    "DesignRead",
    "DesignRequest",
    "DiffLineRead",
    "DisturbanceModelDocument",
    "DisturbanceModelDocumentCrossSpectraType0",
    "DisturbanceModelDocumentPhasesType0Item",
    "DisturbanceModelDocumentProvenanceType0",
    "DisturbanceModelDocumentUnitsType0",
    "DisturbanceModelDocumentVariationType0",
    "DisturbanceModelDocumentVersionType0",
    "DocumentModelInfo",
    "DocumentRead",
    "DocumentReadSource",
    "DocumentSections",
    "DocumentWrite",
    "DocumentsAttachmentsCreateBody",
    "DocumentsAttachmentsCreateBodyKind",
    "DocumentsRenderFormat",
    "DriveProperties",
    "DynamicMassModeRead",
    "DynamicMassRead",
    "DynamicMassReadDofItem",
    "DynamicMassReadRole",
    "DynamicMassRequest",
    "DynamicMassRequestDofType0Item",
    "DynamicMassRequestRole",
    "DynamicsBearingFrequenciesRotatingRingType0",
    "DynamicsDynamicMassFormat",
    "DynamicsEvaluateJobCreate",
    "DynamicsEvaluateParams",
    "DynamicsEvaluateParamsLineQuantity",
    "DynamicsEvaluateParamsOutputsItem",
    "DynamicsEvaluateParamsRepresentationType0",
    "DynamicsEvaluateParamsSpectrumQuantity",
    "DynamicsResultListItem",
    "DynamicsResultListItemKind",
    "DynamicsResultPage",
    "DynamicsResultRead",
    "DynamicsResultReadKind",
    "DynamicsResultReadParams",
    "DynamicsResultReadResolved",
    "DynamicsResultReadSummary",
    "DynamicsResultReadTables",
    "DynamicsResultsDataFormat",
    "DynamicsResultsFigureResponseDynamicsResultsFigure",
    "DynamicsResultsFigureViewType0",
    "DynamicsResultsLinesQuantity",
    "DynamicsResultsListKindType0",
    "EnvelopeEvaluation",
    "EnvelopeEvaluationFigureType0",
    "EnvelopePreview",
    "EnvelopePreviewLinesItem",
    "EnvelopePreviewScale",
    "EquipmentCreate",
    "EquipmentCreateBuild",
    "EquipmentCreateKind",
    "EquipmentPage",
    "EquipmentRead",
    "EquipmentReadBuild",
    "EquipmentReadKind",
    "EquipmentUpdate",
    "EquipmentUpdateBuildType0",
    "EtgParametersBody",
    "EulerAngles",
    "EulerAnglesOrder",
    "EvaluateRead",
    "EvaluateRequest",
    "EvaluateRequestOutput",
    "EvaluateRequestQuantityType0",
    "EvaluateRequestRepresentation",
    "EvaluatedAxis",
    "EvaluatedAxisBasis",
    "EvaluatedAxisQuantity",
    "EvaluationOutput",
    "EvaluationOutputQuantity",
    "EvaluationOutputUnit",
    "EvaluationPointCreate",
    "EvaluationPointPage",
    "EvaluationPointRead",
    "EvaluationPointUpdate",
    "ExportedConditions",
    "ExportedConditionsUnitsType0",
    "ExportedDocument",
    "ExportedDocumentConditions",
    "ExportedDocumentCrossSpectraType0",
    "ExportedDocumentModel",
    "ExportedDocumentPhasesItem",
    "ExportedDocumentProvenance",
    "ExportedDocumentUnits",
    "ExportedDocumentVariationType0",
    "ExportedDocumentVersion",
    "FieldChange",
    "FieldDefinition",
    "FourierSeriesBody",
    "FourierSeriesSent",
    "GyroProperties",
    "GyroSumRequest",
    "GyroValidityJobCreate",
    "GyroValidityParams",
    "GyroValidityParamsCaseAngles",
    "GyroValidityParamsMethod",
    "GyroValidityParamsReference",
    "GyroValidityParamsStart",
    "HarmonicModelBody",
    "HarmonicModelBodySpeedUnit",
    "HarmonicModelSent",
    "HarmonicModelSentSpeedUnit",
    "HistoryEventRead",
    "HistoryEventReadDetails",
    "HistoryPage",
    "IdealWaveformModelBody",
    "IdealWaveformModelBodyOutput",
    "IdealWaveformModelBodyShape",
    "IdealWaveformModelSent",
    "IdealWaveformModelSentOutput",
    "IdealWaveformModelSentShape",
    "InboxItem",
    "InboxRead",
    "IngestOptions",
    "InputRead",
    "InstallationCreate",
    "InstallationPage",
    "InstallationRead",
    "InstallationUpdate",
    "InterfaceFrame",
    "InterfaceRequest",
    "InterfaceRequestMethod",
    "IsolatedGyroLinesBody",
    "IsolatedGyroLinesSent",
    "Isolator",
    "IsolatorIdentifyRead",
    "IsolatorIdentifyReadKind",
    "IsolatorIdentifyReadMethod",
    "IsolatorIdentifyRequest",
    "IsolatorIdentifyRequestMethod",
    "IsolatorLine",
    "IsolatorRead",
    "IsolatorReadGyroSumType0",
    "IsolatorReadLinesItem",
    "IsolatorRequest",
    "IsolatorRequestSpacing",
    "JigCorrectionPage",
    "JigCorrectionRead",
    "JigCorrectionReadProvenance",
    "JigCorrectionReadSummary",
    "JigExcitation",
    "JigExcitationAxis",
    "JigParams",
    "JigParamsCorrection",
    "JobKindPage",
    "JobKindRead",
    "JobKindReadParamsSchema",
    "JobLinks",
    "JobLinksResult",
    "JobPage",
    "JobRead",
    "JobReadParams",
    "JobReadResultType0",
    "JobStatus",
    "JobStatusRead",
    "JoinRead",
    "KistlerGeometry",
    "LineChange",
    "LineEnvelopeRead",
    "LineRead",
    "LineSpectrumBody",
    "LineSpectrumBodyAmplitudeMeaning",
    "LineSpectrumBodyVariationType0",
    "LineSpectrumSent",
    "LineSpectrumSentAmplitudeMeaning",
    "LineSpectrumSentVariationType0",
    "LineSummary",
    "LineSummaryBandHz",
    "LineSummaryContinuous",
    "LineSummaryQuantities",
    "LinesBuild",
    "LinesBuildAxisNames",
    "LinesBuildMissing",
    "LinesDiff",
    "LinesJobCreate",
    "LinesParams",
    "LinesParamsAverage",
    "LinesParamsFloorEstimator",
    "LinesParamsMethod",
    "LinesParamsRefine",
    "LinesParamsWindowType0",
    "LinesRead",
    "Liveness",
    "LossTorqueRead",
    "LossTorqueReadIZzSource",
    "LossTorqueRequest",
    "MassProperties",
    "MassPropertiesInertiaAbout",
    "MeRead",
    "MeUpdate",
    "MeasuredWaveformBody",
    "MeasuredWaveformSent",
    "MeasurementsRecordingsFigureResponseMeasurementsRecordingsFigure",
    "MemberOrganisation",
    "MemberUser",
    "MembershipCreate",
    "MembershipPage",
    "MembershipRead",
    "MembershipUpdate",
    "MissingItem",
    "ModeBody",
    "ModelCreate",
    "ModelCreateItem",
    "ModelPage",
    "ModelRead",
    "ModelReadItem",
    "ModelReadLatestStateType0",
    "ModelUpdate",
    "ModelsListRequirementItemType0",
    "ModelsListStateType0",
    "ModelsVersionsExportFormat",
    "ModelsVersionsExportTable",
    "ModelsVersionsFigureQuantity",
    "ModelsVersionsFigureResponseModelsVersionsFigure",
    "ModelsVersionsSpectrumQuantity",
    "ModelsVersionsSpeedFigureColourScale",
    "ModelsVersionsSpeedFigureResponseModelsVersionsSpeedFigure",
    "ModelsVersionsTimeSeriesFigureResponseModelsVersionsTimeSeriesFigure",
    "MyMembership",
    "OperatingCondition",
    "OperatingConditionDirectionType0",
    "OperatingConditionEnvironmentPhase",
    "OperatingConditionMode",
    "OrganisationCreate",
    "OrganisationKind",
    "OrganisationPage",
    "OrganisationRead",
    "OrganisationUpdate",
    "OtherProperties",
    "ParamBounds",
    "PasswordChange",
    "PreviewChannel",
    "PreviewRead",
    "Problem",
    "ProblemErrorsItem",
    "ProjectCreate",
    "ProjectPage",
    "ProjectRead",
    "ProjectUpdate",
    "Readiness",
    "ReadinessCheck",
    "ReadinessStatus",
    "RecordingPage",
    "RecordingRead",
    "RecordingReadKind",
    "RecordingReadMetadata",
    "RecordingReadProvenance",
    "RenderedDocument",
    "RenderedDocumentFigures",
    "RenderedDocumentFiguresAdditionalProperty",
    "RequirementSetCreate",
    "RequirementSetCreateItem",
    "RequirementSetCreateLinesItem",
    "RequirementSetPage",
    "RequirementSetRead",
    "RequirementSetReadItem",
    "RequirementSetReadLinesItem",
    "RequirementSetUpdate",
    "RequirementSetUpdateLinesType0Item",
    "RequirementsEnvelopeScale",
    "RequirementsListItemType0",
    "ResolvedVersion",
    "ReviewCommentRead",
    "ReviewThreadPage",
    "ReviewThreadRead",
    "ReviewsApprovedModelsItemType0",
    "ReviewsDiffFigureResponseReviewsDiffFigure",
    "Role",
    "RunCreate",
    "RunCreateRole",
    "RunPage",
    "RunRead",
    "RunReadRole",
    "RunUpdate",
    "ScenarioCreate",
    "ScenarioEntry",
    "ScenarioPage",
    "ScenarioRead",
    "ScenarioUpdate",
    "SectionDiff",
    "Sensitivity",
    "SensitivityAxis",
    "SensitivityUnit",
    "SeriesRead",
    "SessionRead",
    "SignInRequest",
    "SineSeriesBody",
    "SineSeriesSent",
    "SpectrogramJobCreate",
    "SpectrogramParams",
    "SpectrogramParamsAverage",
    "SpectrogramParamsWindowType0",
    "SpectrumBuild",
    "SpectrumBuildAxisNames",
    "SpectrumBuildQuantity",
    "SpectrumEvaluation",
    "SpectrumJobCreate",
    "SpectrumParams",
    "SpectrumParamsAverage",
    "SpectrumParamsJigCorrectionType0",
    "SpectrumParamsWindowType0",
    "SpectrumRead",
    "SpectrumSummary",
    "SpectrumSummaryAmplitudeScalingType0",
    "SpectrumSummaryKind",
    "SpeedSpectrumBody",
    "SpeedSpectrumBodyForm",
    "SpeedSpectrumBodyVariationType0",
    "SpeedSpectrumSent",
    "SpeedSpectrumSentForm",
    "SpeedSpectrumSentVariationType0",
    "SpeedSweepRow",
    "SpeedSweepRowAxisMarginDb",
    "StabilityRequirement",
    "StabilityRequirementMetric",
    "StaticMassRead",
    "StatisticsBuild",
    "StatisticsBuildAxisNames",
    "StatisticsJobCreate",
    "StatisticsModelBody",
    "StatisticsModelBodySigmaForm",
    "StatisticsModelSent",
    "StatisticsModelSentSigmaForm",
    "StatisticsParams",
    "StatisticsParamsSigmaForm",
    "StatisticsParamsSpikeMethod",
    "StatisticsParamsSpikeScope",
    "StepperDriveModelBody",
    "StepperDriveModelBodyDirection",
    "StepperDriveModelBodyMotorModel",
    "StepperDriveModelSent",
    "StepperDriveModelSentDirection",
    "StepperDriveModelSentMotorModel",
    "StepperRead",
    "StepperReadRepresentation",
    "StepperRequest",
    "StepperRequestDirection",
    "StepperRequestMotorModel",
    "TimeSeriesAxis",
    "TimeSeriesEvaluation",
    "TokenCreate",
    "TokenCreated",
    "TokenPage",
    "TokenRead",
    "TokenScope",
    "TransferFunctionPage",
    "TransferFunctionRead",
    "TransferJobCreate",
    "TransferParams",
    "TransferParamsAverage",
    "TransferParamsWindowType0",
    "TransitionPage",
    "TransitionRead",
    "TransitionReadDetails",
    "TransitionRequest",
    "TransitionRequestAction",
    "UploadCreate",
    "UploadPage",
    "UploadRead",
    "UploadReadInspectionType0",
    "UploadReadState",
    "UserCreate",
    "UserPage",
    "UserRead",
    "UserRef",
    "UserUpdate",
    "VariationInput",
    "VariationRead",
    "VariationReadQuantity",
    "VariationReadRecord",
    "VariationReadUnmatchedItem",
    "VariationRequest",
    "VariationRequestBasis",
    "VariationRequestMissing",
    "VariationRequestQuantity",
    "VariationSpec",
    "VariationSpecMethod",
    "VariationSpecNominalType0",
    "VerdictRead",
    "VerdictReadVerdict",
    "VersionCreate",
    "VersionCreateVariationType0",
    "VersionDiff",
    "VersionRead",
    "VersionReadKindsItem",
    "VersionReadProvenance",
    "VersionReadState",
    "VersionReadVariationType0",
    "VersionRef",
    "VersionSummary",
    "VersionSummaryKindsItem",
    "VersionSummaryPage",
    "VersionSummaryState",
    "WaterfallBuild",
    "WaterfallBuildAxisNames",
    "WaterfallBuildMode",
    "WaterfallBuildQuantity",
    "WaterfallJobCreate",
    "WaterfallParams",
    "WaterfallParamsAverage",
    "WaterfallParamsWindowType0",
    "WheelAnalyticalModelBody",
    "WheelAnalyticalModelBodySense",
    "WheelAnalyticalModelBodySpeedUnit",
    "WheelAnalyticalModelBodyTransmitted",
    "WheelAnalyticalModelSent",
    "WheelAnalyticalModelSentSense",
    "WheelAnalyticalModelSentSpeedUnit",
    "WheelAnalyticalModelSentTransmitted",
    "WheelFitJobCreate",
    "WheelFitParams",
    "WheelFitParamsAverage",
    "WheelFitParamsModeGain",
    "WheelFitParamsModeModel",
    "WheelFitParamsWindowType0",
    "WheelProperties",
    "WheelStructureBody",
    "WhirlRead",
    "WhirlRequest",
    "ZeroCrossingRead",
    "ZeroCrossingReadSpeedUnit",
    "ZeroCrossingRequest",
    "ZeroCrossingRequestSpeedUnitType0",
)
