/**
 * "Show fitted modes from …" on the waterfall result and the Campbell page: picks one of the equipment's
 * wheel-fit results (``GET …/dynamics/results?kind=wheel_fit&equipment_id=``) and one of its components; the
 * page sends the choice back to the server (``wheel_fit_id`` / ``wheel_fit_component``, see ``wheelFit.ts``),
 * which redraws its figure with the fitted modes as dotted red lines. A link opens the fit itself.
 */
import { api, apiList } from "../../api/http";
import { formatDateTime } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { Link, routePath } from "../../router";
import { SelectField, useLoad } from "../../ui/common";
import { defaultComponent, fitOptions, fittedComponents, type FitListItem, type ModeChoice } from "./wheelFit";

export function FittedModesPicker({
  projectId,
  equipmentId,
  value,
  onChange,
  preferredComponent,
}: {
  projectId: string;
  equipmentId: string;
  value: ModeChoice;
  onChange: (choice: ModeChoice) => void;
  /** the component chosen when a fit is picked (a waterfall's channel) */
  preferredComponent?: string | null;
}) {
  const { t, locale } = useI18n();
  const list = useLoad(
    (signal) =>
      apiList("/api/v1/projects/{project_id}/dynamics/results", {
        path: { project_id: projectId },
        query: { kind: "wheel_fit", equipment_id: equipmentId },
        signal,
      }) as Promise<FitListItem[]>,
    [projectId, equipmentId],
  );
  const fit = useLoad(
    (signal) =>
      value.fitId
        ? api("get", "/api/v1/projects/{project_id}/dynamics/results/{dynamics_result_id}", {
            path: { project_id: projectId, dynamics_result_id: value.fitId },
            signal,
          })
        : Promise.resolve(null),
    [projectId, value.fitId],
  );
  const options = fitOptions(list.data ?? [], (iso) => formatDateTime(iso, locale));
  const components = fittedComponents(fit.data?.summary);
  if (!list.data || (options.length === 0 && !value.fitId)) {
    return list.data ? <p className="muted" data-testid="fitted-modes-none">{t("modes.noFits")}</p> : null;
  }
  const pick = (fitId: string) => onChange(fitId ? { fitId, component: null } : { fitId: null, component: null });
  const current = value.component ?? defaultComponent(components, preferredComponent);
  return (
    <div className="plot-controls fitted-modes" role="group" aria-label={t("modes.showFrom")} data-testid="fitted-modes">
      <SelectField
        label={t("modes.showFrom")}
        value={value.fitId ?? ""}
        onChange={pick}
        options={[{ value: "", label: t("modes.none") }, ...options]}
        data-testid="fitted-modes-fit"
      />
      {value.fitId && components.length > 1 && (
        <SelectField
          label={t("modes.component")}
          value={current ?? ""}
          onChange={(c) => onChange({ fitId: value.fitId, component: c || null })}
          options={components.map((c) => ({
            value: c.name,
            label: `${c.name} (${t("modes.count", { n: String((c.modes ?? []).length) })})`,
          }))}
          data-testid="fitted-modes-component"
        />
      )}
      {value.fitId && (
        <Link to={routePath({ name: "wheelFit", projectId, resultId: value.fitId })} data-testid="fitted-modes-open">
          {t("modes.openFit")}
        </Link>
      )}
    </div>
  );
}
