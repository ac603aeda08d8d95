/**
 * The spacecraft configuration of the budget (``/projects/:p/budget/config``): installations (model and
 * version, interface point, orientation), operating scenarios, evaluation points with their requirements,
 * and the transfer-function upload. The forms check what they can (editorState.ts) and show the server's
 * 422 messages on the fields they name.
 */
import "./budget.css";
import { useReducer, useState, type ReactNode } from "react";
import { api, apiList, buildUrl, csrfHeaders } from "../../api/http";
import { fieldErrors, problemFromResponse } from "../../api/problem";
import { formatQuantity, formatVector } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { Link, routePath } from "../../router";
import { useSession } from "../../session";
import { Loading, NumberField, ProblemMessage, ProjectBreadcrumbs, SelectField, TextField, problemOf, useLoad } from "../../ui/common";
import { canEditBudget } from "./access";
import {
  METRICS,
  NEW_INSTALLATION,
  ORDERS,
  checkInstallation,
  checkPoint,
  checkScenario,
  installationBody,
  installationReducer,
  newEntry,
  pointBody,
  pointReducer,
  scenarioBody,
  scenarioReducer,
  type ErrorCode,
  type InstallationForm,
  type PointForm,
  type ScenarioForm,
  type SpeedMode,
} from "./editorState";

const P = "/api/v1/projects/{project_id}/budget";

function useConfig(projectId: string) {
  return useLoad(
    async (signal) => {
      const path = { project_id: projectId };
      const [project, installations, scenarios, points, tfs, models] = await Promise.all([
        api("get", "/api/v1/projects/{project_id}", { path, signal }),
        apiList(`${P}/installations`, { path, signal }),
        apiList(`${P}/scenarios`, { path, signal }),
        apiList(`${P}/points`, { path, signal }),
        apiList(`${P}/transfer-functions`, { path, signal }),
        apiList("/api/v1/projects/{project_id}/models", { path, signal }),
      ]);
      return { project, installations, scenarios, points, tfs, models };
    },
    [projectId],
  );
}
type Config = NonNullable<ReturnType<typeof useConfig>["data"]>;

/** Client codes → messages, server messages over them (the server's are the authority). */
function useErrors(local: Record<string, ErrorCode>, serverError: unknown): (key: string) => string | undefined {
  const { t } = useI18n();
  const server = fieldErrors(problemOf(serverError));
  return (key) => server[key] ?? (local[key] ? t(`budget.err.${local[key]}` as MessageKey) : undefined);
}

export function BudgetConfigPage({ projectId }: { projectId: string }) {
  const { t } = useI18n();
  const { me } = useSession();
  const config = useConfig(projectId);
  if (config.error) return <ProblemMessage error={config.error} />;
  if (!config.data) return <Loading />;
  const data = config.data;
  const editable = canEditBudget(me, projectId);
  return (
    <section className="budget-config" aria-labelledby="budget-config-title" data-testid="budget-config">
      <ProjectBreadcrumbs
        projectId={projectId}
        projectName={data.project.name}
        items={[{ label: t("budget.title"), to: routePath({ name: "budget", projectId }) }, { label: t("budget.config") }]}
      />
      <div className="page-head">
        <h1 id="budget-config-title">{t("budget.config")}</h1>
        <div className="page-actions">
          <Link to={routePath({ name: "budget", projectId })}>{t("budget.backToBudget")}</Link>
        </div>
      </div>
      {!editable && <p className="muted">{t("budget.readOnly")}</p>}
      <Installations projectId={projectId} data={data} editable={editable} reload={config.reload} />
      <Scenarios projectId={projectId} data={data} editable={editable} reload={config.reload} />
      <Points projectId={projectId} data={data} editable={editable} reload={config.reload} />
      <TransferFunctions projectId={projectId} data={data} editable={editable} reload={config.reload} />
    </section>
  );
}

interface SectionProps {
  projectId: string;
  data: Config;
  editable: boolean;
  reload: () => void;
}

function Section({ title, hint, testId, children }: { title: string; hint: string; testId: string; children: ReactNode }) {
  return (
    <section className="card" data-testid={testId}>
      <h2>{title}</h2>
      <p className="hint">{hint}</p>
      {children}
    </section>
  );
}

function Actions({ onCancel, creating }: { onCancel: () => void; creating: boolean }) {
  const { t } = useI18n();
  return (
    <div className="form-actions">
      <button type="submit" className="button-primary">
        {creating ? t("budget.create") : t("budget.save")}
      </button>
      <button type="button" onClick={onCancel}>
        {t("budget.cancel")}
      </button>
    </div>
  );
}

async function send(method: "post" | "patch" | "delete", url: string, body?: unknown): Promise<void> {
  const res = await fetch(url, {
    method: method.toUpperCase(),
    credentials: "same-origin",
    headers: { Accept: "application/json", ...csrfHeaders(method.toUpperCase()), ...(body ? { "Content-Type": "application/json" } : {}) },
    body: body ? JSON.stringify(body) : undefined,
  });
  if (!res.ok) throw await problemFromResponse(res);
}

// --- installations --------------------------------------------------------------------------------------

type Inst = Config["installations"][number];

function formOf(i: Inst): InstallationForm {
  // the read gives R as a matrix; the editor edits Euler angles (ZYX): recover them from R
  const R = i.rotation;
  const pitch = (-Math.asin(Math.max(-1, Math.min(1, R[2][0]))) * 180) / Math.PI;
  const roll = (Math.atan2(R[2][1], R[2][2]) * 180) / Math.PI;
  const yaw = (Math.atan2(R[1][0], R[0][0]) * 180) / Math.PI;
  const r6 = (v: number) => String(Math.round(v * 1e6) / 1e6);
  return {
    label: i.label,
    group: i.group,
    model_id: i.model_id,
    model_version_id: i.model_version_id ?? "",
    position: i.position_m.map(String) as [string, string, string],
    roll: r6(roll),
    pitch: r6(pitch),
    yaw: r6(yaw),
    order: "ZYX",
    description: i.description,
  };
}

function Installations({ projectId, data, editable, reload }: SectionProps) {
  const { t, locale } = useI18n();
  const [editing, setEditing] = useState<Inst | "new" | null>(null);
  const [error, setError] = useState<unknown>(null);
  const remove = async (i: Inst) => {
    if (!window.confirm(t("budget.deleteConfirm", { name: i.label }))) return;
    try {
      await send("delete", buildUrl(`${P}/installations/{installation_id}`, { project_id: projectId, installation_id: i.id }));
      setError(null);
      reload();
    } catch (e) {
      setError(e);
    }
  };
  return (
    <Section title={t("budget.installations")} hint={t("budget.installationsHint")} testId="budget-installations">
      <ProblemMessage error={error} compact />
      <table className="table">
        <thead>
          <tr>
            <th>{t("budget.label")}</th>
            <th>{t("budget.group")}</th>
            <th>{t("budget.model")}</th>
            <th>{t("budget.versionUsed")}</th>
            <th>{t("budget.position")}</th>
            <th />
          </tr>
        </thead>
        <tbody>
          {data.installations.map((i) => (
            <tr key={i.id}>
              <td>{i.label}</td>
              <td>{i.group || "—"}</td>
              <td>{i.model_name}</td>
              <td>
                {i.version ? `v${i.version.number} (${i.version.state})` : t("budget.noApproved")}
                {i.version?.draft && <span className="flag flag-draft">{t("budget.draft")}</span>}
              </td>
              <td>{formatVector(i.position_m, "m", locale)}</td>
              <td>
                {editable && (
                  <>
                    <button type="button" onClick={() => setEditing(i)}>
                      {t("budget.edit")}
                    </button>{" "}
                    <button type="button" onClick={() => void remove(i)}>
                      {t("budget.delete")}
                    </button>
                  </>
                )}
              </td>
            </tr>
          ))}
        </tbody>
      </table>
      {editable && editing === null && (
        <button type="button" onClick={() => setEditing("new")} data-testid="installation-new">
          {t("budget.installation.new")}
        </button>
      )}
      {editing !== null && (
        <InstallationEditor
          key={editing === "new" ? "new" : editing.id}
          projectId={projectId}
          models={data.models}
          row={editing === "new" ? null : editing}
          onDone={() => {
            setEditing(null);
            reload();
          }}
          onCancel={() => setEditing(null)}
        />
      )}
    </Section>
  );
}

function InstallationEditor({
  projectId,
  models,
  row,
  onDone,
  onCancel,
}: {
  projectId: string;
  models: Config["models"];
  row: Inst | null;
  onDone: () => void;
  onCancel: () => void;
}) {
  const { t } = useI18n();
  const [form, dispatch] = useReducer(installationReducer, row ? formOf(row) : { ...NEW_INSTALLATION, model_id: models[0]?.id ?? "" });
  const [tried, setTried] = useState(false);
  const [error, setError] = useState<unknown>(null);
  const versions = useLoad(
    async (signal) =>
      form.model_id
        ? apiList("/api/v1/projects/{project_id}/models/{model_id}/versions", { path: { project_id: projectId, model_id: form.model_id }, signal })
        : [],
    [form.model_id],
  );
  const local = tried ? checkInstallation(form) : {};
  const err = useErrors(local, error);
  const submit = async () => {
    setTried(true);
    if (Object.keys(checkInstallation(form)).length) return;
    try {
      if (row) await send("patch", buildUrl(`${P}/installations/{installation_id}`, { project_id: projectId, installation_id: row.id }), installationBody(form));
      else await send("post", buildUrl(`${P}/installations`, { project_id: projectId }), installationBody(form));
      onDone();
    } catch (e) {
      setError(e);
    }
  };
  const set = (field: Exclude<keyof InstallationForm, "position">) => (value: string) => dispatch({ type: "set", field, value });
  return (
    <form
      className="budget-editor"
      data-testid="installation-editor"
      noValidate
      onSubmit={(e) => {
        e.preventDefault();
        void submit();
      }}
    >
      <h3>{row ? t("budget.installation.edit", { label: row.label }) : t("budget.installation.new")}</h3>
      <div className="row">
        <TextField label={t("budget.label")} name="label" value={form.label} onChange={set("label")} hint={t("budget.labelHint")} error={err("label")} maxLength={64} />
        <TextField label={t("budget.group")} name="group" value={form.group} onChange={set("group")} hint={t("budget.groupHint")} error={err("group")} maxLength={64} />
        <SelectField
          label={t("budget.model")}
          name="model_id"
          value={form.model_id}
          onChange={set("model_id")}
          options={models.map((m) => ({ value: m.id, label: m.name }))}
          error={err("model_id")}
        />
        <SelectField
          label={t("budget.version")}
          name="model_version_id"
          value={form.model_version_id}
          onChange={set("model_version_id")}
          options={[
            { value: "", label: t("budget.versionApproved") },
            ...(versions.data ?? []).map((v) => ({ value: v.id, label: `v${v.number} (${v.state})` })),
          ]}
          error={err("model_version_id")}
        />
      </div>
      <fieldset>
        <legend>{t("budget.position")}</legend>
        <div className="row">
          {(["x", "y", "z"] as const).map((axis, i) => (
            <NumberField
              key={axis}
              label={t("budget.positionAxis", { axis })}
              unit="m"
              value={form.position[i]}
              onChange={(value) => dispatch({ type: "position", index: i as 0 | 1 | 2, value })}
              error={err(`position_m.${i}`) ?? (i === 0 ? err("position_m") : undefined)}
            />
          ))}
        </div>
      </fieldset>
      <fieldset>
        <legend>{t("budget.orientation")}</legend>
        <div className="row">
          <NumberField label={t("budget.roll")} unit="deg" value={form.roll} onChange={set("roll")} error={err("euler_deg.roll_deg") ?? err("rotation")} />
          <NumberField label={t("budget.pitch")} unit="deg" value={form.pitch} onChange={set("pitch")} error={err("euler_deg.pitch_deg")} />
          <NumberField label={t("budget.yaw")} unit="deg" value={form.yaw} onChange={set("yaw")} error={err("euler_deg.yaw_deg")} />
          <SelectField label={t("budget.order")} value={form.order} onChange={set("order")} options={ORDERS.map((o) => ({ value: o, label: o }))} error={err("euler_deg.order") ?? err("euler_deg")} />
        </div>
      </fieldset>
      {error && Object.keys(fieldErrors(problemOf(error))).length === 0 ? <ProblemMessage error={error} compact /> : null}
      <Actions onCancel={onCancel} creating={!row} />
    </form>
  );
}

// --- scenarios ------------------------------------------------------------------------------------------

type Scen = Config["scenarios"][number];

function scenarioFormOf(s: Scen): ScenarioForm {
  return {
    name: s.name,
    description: s.description,
    entries: s.entries.map((e) => ({
      installation_id: e.installation_id,
      on: e.on ?? true,
      mode: e.speed_range_rpm ? "range" : e.speed_rpm != null ? "constant" : "none",
      speed: e.speed_rpm != null ? String(e.speed_rpm) : "",
      low: e.speed_range_rpm ? String(e.speed_range_rpm[0]) : "",
      high: e.speed_range_rpm ? String(e.speed_range_rpm[1]) : "",
      step: e.speed_step_rpm != null ? String(e.speed_step_rpm) : "",
      duty: String(e.duty ?? 1),
    })),
  };
}

function Scenarios({ projectId, data, editable, reload }: SectionProps) {
  const { t } = useI18n();
  const [editing, setEditing] = useState<Scen | "new" | null>(null);
  const [error, setError] = useState<unknown>(null);
  const label = (id: string) => data.installations.find((i) => i.id === id)?.label ?? id;
  const remove = async (s: Scen) => {
    if (!window.confirm(t("budget.deleteConfirm", { name: s.name }))) return;
    try {
      await send("delete", buildUrl(`${P}/scenarios/{scenario_id}`, { project_id: projectId, scenario_id: s.id }));
      reload();
    } catch (e) {
      setError(e);
    }
  };
  return (
    <Section title={t("budget.scenarios")} hint={t("budget.scenariosHint")} testId="budget-scenarios">
      <ProblemMessage error={error} compact />
      <ul>
        {data.scenarios.map((s) => (
          <li key={s.id}>
            <strong>{s.name}</strong> — {s.entries.filter((e) => e.on ?? true).map((e) => label(e.installation_id)).join(", ")}
            {s.sweep_points > 1 && <span className="muted"> · {t("budget.sweepPoints", { n: s.sweep_points })}</span>}
            {editable && (
              <>
                {" "}
                <button type="button" onClick={() => setEditing(s)}>
                  {t("budget.edit")}
                </button>{" "}
                <button type="button" onClick={() => void remove(s)}>
                  {t("budget.delete")}
                </button>
              </>
            )}
          </li>
        ))}
      </ul>
      {editable && editing === null && (
        <button type="button" onClick={() => setEditing("new")} data-testid="scenario-new">
          {t("budget.scenario.new")}
        </button>
      )}
      {editing !== null && (
        <ScenarioEditor
          key={editing === "new" ? "new" : editing.id}
          projectId={projectId}
          installations={data.installations}
          row={editing === "new" ? null : editing}
          onDone={() => {
            setEditing(null);
            reload();
          }}
          onCancel={() => setEditing(null)}
        />
      )}
    </Section>
  );
}

function ScenarioEditor({
  projectId,
  installations,
  row,
  onDone,
  onCancel,
}: {
  projectId: string;
  installations: Inst[];
  row: Scen | null;
  onDone: () => void;
  onCancel: () => void;
}) {
  const { t } = useI18n();
  const [form, dispatch] = useReducer(scenarioReducer, row ? scenarioFormOf(row) : { name: "", description: "", entries: installations.map((i) => newEntry(i.id)) });
  const [tried, setTried] = useState(false);
  const [error, setError] = useState<unknown>(null);
  const err = useErrors(tried ? checkScenario(form) : {}, error);
  const label = (id: string) => installations.find((i) => i.id === id)?.label ?? id;
  const missing = installations.filter((i) => !form.entries.some((e) => e.installation_id === i.id));
  const submit = async () => {
    setTried(true);
    if (Object.keys(checkScenario(form)).length) return;
    try {
      if (row) await send("patch", buildUrl(`${P}/scenarios/{scenario_id}`, { project_id: projectId, scenario_id: row.id }), scenarioBody(form));
      else await send("post", buildUrl(`${P}/scenarios`, { project_id: projectId }), scenarioBody(form));
      onDone();
    } catch (e) {
      setError(e);
    }
  };
  return (
    <form
      className="budget-editor"
      data-testid="scenario-editor"
      noValidate
      onSubmit={(e) => {
        e.preventDefault();
        void submit();
      }}
    >
      <h3>{row ? t("budget.scenario.edit", { name: row.name }) : t("budget.scenario.new")}</h3>
      <TextField label={t("budget.name")} value={form.name} onChange={(value) => dispatch({ type: "name", value })} error={err("name")} maxLength={200} />
      <h4>{t("budget.entries")}</h4>
      {err("entries") && <p className="field-error">{err("entries")}</p>}
      {form.entries.map((x, i) => {
        const at = `entries.${i}`;
        const patch = (p: Partial<typeof x>) => dispatch({ type: "entry", index: i, patch: p });
        return (
          <fieldset key={x.installation_id}>
            <legend>{label(x.installation_id)}</legend>
            <div className="row">
              <label>
                <input type="checkbox" checked={x.on} onChange={(e) => patch({ on: e.target.checked })} /> {t("budget.on")}
              </label>
              <SelectField
                label={t("budget.speedMode")}
                value={x.mode}
                onChange={(v) => patch({ mode: v as SpeedMode })}
                options={(["none", "constant", "range"] as const).map((m) => ({ value: m, label: t(`budget.speedMode.${m}`) }))}
              />
              {x.mode === "constant" && <NumberField label={t("budget.speed")} unit="rpm" value={x.speed} onChange={(v) => patch({ speed: v })} error={err(`${at}.speed_rpm`)} />}
              {x.mode === "range" && (
                <>
                  <NumberField label={t("budget.speedLow")} unit="rpm" value={x.low} onChange={(v) => patch({ low: v })} error={err(`${at}.speed_range_rpm`)} />
                  <NumberField label={t("budget.speedHigh")} unit="rpm" value={x.high} onChange={(v) => patch({ high: v })} />
                  <NumberField label={t("budget.speedStep")} unit="rpm" value={x.step} onChange={(v) => patch({ step: v })} error={err(`${at}.speed_step_rpm`)} />
                </>
              )}
              <NumberField label={t("budget.duty")} value={x.duty} onChange={(v) => patch({ duty: v })} error={err(`${at}.duty`)} />
              <button type="button" onClick={() => dispatch({ type: "removeEntry", index: i })}>
                {t("budget.remove")}
              </button>
            </div>
            {err(at) && <p className="field-error">{err(at)}</p>}
          </fieldset>
        );
      })}
      {missing.map((i) => (
        <button key={i.id} type="button" onClick={() => dispatch({ type: "addEntry", installation_id: i.id })}>
          {t("budget.addEntry")} {i.label}
        </button>
      ))}
      {error && Object.keys(fieldErrors(problemOf(error))).length === 0 ? <ProblemMessage error={error} compact /> : null}
      <Actions onCancel={onCancel} creating={!row} />
    </form>
  );
}

// --- evaluation points ----------------------------------------------------------------------------------

type Point = Config["points"][number];

function pointFormOf(p: Point): PointForm {
  return {
    name: p.name,
    description: p.description,
    outputs: p.outputs.map((o) => ({
      name: o.name,
      quantity: o.quantity,
      requirements: (o.requirements ?? []).map((r) => ({
        metric: r.metric,
        window: r.window_s != null ? String(r.window_s) : "",
        averaging: r.averaging_window_s != null ? String(r.averaging_window_s) : "",
        limit: String(r.limit),
      })),
    })),
  };
}

function Points({ projectId, data, editable, reload }: SectionProps) {
  const { t, locale } = useI18n();
  const [editing, setEditing] = useState<Point | "new" | null>(null);
  const [error, setError] = useState<unknown>(null);
  const remove = async (p: Point) => {
    if (!window.confirm(t("budget.deleteConfirm", { name: p.name }))) return;
    try {
      await send("delete", buildUrl(`${P}/points/{point_id}`, { project_id: projectId, point_id: p.id }));
      reload();
    } catch (e) {
      setError(e);
    }
  };
  return (
    <Section title={t("budget.points")} hint={t("budget.pointsHint")} testId="budget-points">
      <ProblemMessage error={error} compact />
      <ul>
        {data.points.map((p) => (
          <li key={p.id}>
            <strong>{p.name}</strong> —{" "}
            {p.outputs
              .map(
                (o) =>
                  `${o.name} (${(o.requirements ?? [])
                    .map((r) => `${t(`budget.metric.${r.metric}` as MessageKey)}${r.window_s != null ? ` ${formatQuantity(r.window_s, "s", locale)}` : ""} ≤ ${formatQuantity(r.limit, o.unit, locale)}`)
                    .join(", ")})`,
              )
              .join("; ")}
            {editable && (
              <>
                {" "}
                <button type="button" onClick={() => setEditing(p)}>
                  {t("budget.edit")}
                </button>{" "}
                <button type="button" onClick={() => void remove(p)}>
                  {t("budget.delete")}
                </button>
              </>
            )}
          </li>
        ))}
      </ul>
      {editable && editing === null && (
        <button type="button" onClick={() => setEditing("new")} data-testid="point-new">
          {t("budget.point.new")}
        </button>
      )}
      {editing !== null && (
        <PointEditor
          key={editing === "new" ? "new" : editing.id}
          projectId={projectId}
          row={editing === "new" ? null : editing}
          onDone={() => {
            setEditing(null);
            reload();
          }}
          onCancel={() => setEditing(null)}
        />
      )}
    </Section>
  );
}

function PointEditor({ projectId, row, onDone, onCancel }: { projectId: string; row: Point | null; onDone: () => void; onCancel: () => void }) {
  const { t } = useI18n();
  const [form, dispatch] = useReducer(pointReducer, row ? pointFormOf(row) : { name: "", description: "", outputs: [{ name: "", quantity: "los_angle", requirements: [] }] });
  const [tried, setTried] = useState(false);
  const [error, setError] = useState<unknown>(null);
  const err = useErrors(tried ? checkPoint(form) : {}, error);
  const submit = async () => {
    setTried(true);
    if (Object.keys(checkPoint(form)).length) return;
    try {
      if (row) await send("patch", buildUrl(`${P}/points/{point_id}`, { project_id: projectId, point_id: row.id }), pointBody(form));
      else await send("post", buildUrl(`${P}/points`, { project_id: projectId }), pointBody(form));
      onDone();
    } catch (e) {
      setError(e);
    }
  };
  return (
    <form
      className="budget-editor"
      data-testid="point-editor"
      noValidate
      onSubmit={(e) => {
        e.preventDefault();
        void submit();
      }}
    >
      <h3>{row ? t("budget.point.edit", { name: row.name }) : t("budget.point.new")}</h3>
      <TextField label={t("budget.name")} value={form.name} onChange={(value) => dispatch({ type: "name", value })} error={err("name")} hint={t("budget.labelHint")} maxLength={64} />
      {err("outputs") && <p className="field-error">{err("outputs")}</p>}
      {form.outputs.map((o, i) => (
        <fieldset key={i}>
          <legend>
            {t("budget.output")} {i + 1}
          </legend>
          <div className="row">
            <TextField label={t("budget.outputName")} value={o.name} onChange={(name) => dispatch({ type: "output", index: i, patch: { name } })} error={err(`outputs.${i}.name`)} maxLength={64} />
            <SelectField
              label={t("budget.quantity")}
              value={o.quantity}
              onChange={(q) => dispatch({ type: "output", index: i, patch: { quantity: q as "los_angle" | "acceleration" } })}
              options={(["los_angle", "acceleration"] as const).map((q) => ({ value: q, label: t(`budget.quantity.${q}`) }))}
              error={err(`outputs.${i}.unit`)}
            />
            <button type="button" onClick={() => dispatch({ type: "removeOutput", index: i })}>
              {t("budget.remove")}
            </button>
          </div>
          {o.requirements.map((r, j) => {
            const at = `outputs.${i}.requirements.${j}`;
            const unit = o.quantity === "los_angle" ? "rad" : "m/s^2";
            const patch = (p: Partial<typeof r>) => dispatch({ type: "requirement", output: i, index: j, patch: p });
            return (
              <div className="row" key={j}>
                <SelectField
                  label={t("budget.metric")}
                  value={r.metric}
                  onChange={(m) => patch({ metric: m as (typeof METRICS)[number] })}
                  options={METRICS.map((m) => ({ value: m, label: t(`budget.metric.${m}`) }))}
                />
                {r.metric !== "rms" && <NumberField label={t("budget.window")} unit="s" value={r.window} onChange={(v) => patch({ window: v })} error={err(`${at}.window_s`)} />}
                {r.metric === "windowed_stability" && (
                  <NumberField label={t("budget.averaging")} unit="s" value={r.averaging} onChange={(v) => patch({ averaging: v })} error={err(`${at}.averaging_window_s`)} />
                )}
                <NumberField label={t("budget.limit")} unit={unit} value={r.limit} onChange={(v) => patch({ limit: v })} error={err(`${at}.limit`)} />
                <button type="button" onClick={() => dispatch({ type: "removeRequirement", output: i, index: j })}>
                  {t("budget.remove")}
                </button>
              </div>
            );
          })}
          <button type="button" onClick={() => dispatch({ type: "addRequirement", output: i })}>
            {t("budget.addRequirement")}
          </button>
        </fieldset>
      ))}
      <button type="button" onClick={() => dispatch({ type: "addOutput" })}>
        {t("budget.addOutput")}
      </button>
      {error && Object.keys(fieldErrors(problemOf(error))).length === 0 ? <ProblemMessage error={error} compact /> : null}
      <Actions onCancel={onCancel} creating={!row} />
    </form>
  );
}

// --- transfer functions ---------------------------------------------------------------------------------

function TransferFunctions({ projectId, data, editable, reload }: SectionProps) {
  const { t, locale } = useI18n();
  const [file, setFile] = useState<File | null>(null);
  const [name, setName] = useState("");
  const [nodes, setNodes] = useState("");
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<unknown>(null);
  const [tried, setTried] = useState(false);
  const local: Record<string, ErrorCode> = {};
  if (tried && !file) local.file = "required";
  if (tried && !name.trim()) local.name = "required";
  const err = useErrors(local, error);
  const upload = async () => {
    setTried(true);
    if (!file || !name.trim()) return;
    const form = new FormData();
    form.append("file", file, file.name);
    form.append("name", name.trim());
    if (nodes.trim()) form.append("uff_nodes", nodes.trim());
    setBusy(true);
    try {
      const res = await fetch(buildUrl(`${P}/transfer-functions`, { project_id: projectId }), {
        method: "POST",
        credentials: "same-origin",
        headers: { Accept: "application/json", ...csrfHeaders("POST") },
        body: form,
      });
      if (!res.ok) throw await problemFromResponse(res);
      setError(null);
      setTried(false);
      setFile(null);
      setName("");
      reload();
    } catch (e) {
      setError(e);
    } finally {
      setBusy(false);
    }
  };
  const remove = async (id: string, tfName: string) => {
    if (!window.confirm(t("budget.deleteConfirm", { name: tfName }))) return;
    try {
      await send("delete", buildUrl(`${P}/transfer-functions/{transfer_function_id}`, { project_id: projectId, transfer_function_id: id }));
      reload();
    } catch (e) {
      setError(e);
    }
  };
  const unknownFields = Object.keys(fieldErrors(problemOf(error))).filter((k) => !["file", "name", "uff_nodes"].includes(k));
  return (
    <Section title={t("budget.transferFunctions")} hint={t("budget.tfHint")} testId="budget-transfer-functions">
      <ul>
        {data.tfs.map((x) => (
          <li key={x.id}>
            <strong>{x.name}</strong> ({x.source_format}) —{" "}
            {t("budget.tf.grid", { n: x.n_freq, lo: formatQuantity(x.f_min_hz, "Hz", locale), hi: formatQuantity(x.f_max_hz, "Hz", locale) })}
            {(x.has_structure_mass || x.has_source_mass) && <span className="muted"> · {t("budget.tf.masses")}</span>}
            {editable && (
              <>
                {" "}
                <button type="button" onClick={() => void remove(x.id, x.name)}>
                  {t("budget.delete")}
                </button>
              </>
            )}
          </li>
        ))}
      </ul>
      {editable && (
        <form
          className="budget-editor"
          data-testid="tf-upload"
          noValidate
          onSubmit={(e) => {
            e.preventDefault();
            void upload();
          }}
        >
          <h3>{t("budget.tf.upload")}</h3>
          <div className="row">
            <div className={`field ${err("file") ? "field-invalid" : ""}`}>
              <label htmlFor="tf-file">{t("budget.tf.file")}</label>
              <input id="tf-file" type="file" accept=".h5,.hdf5,.mat,.uff,.unv" onChange={(e) => setFile(e.target.files?.[0] ?? null)} />
              {err("file") && (
                <p className="field-error" role="alert">
                  {err("file")}
                </p>
              )}
            </div>
            <TextField label={t("budget.name")} name="tf-name" value={name} onChange={setName} error={err("name")} maxLength={200} />
            <TextField label={t("budget.tf.uffNodes")} name="uff_nodes" value={nodes} onChange={setNodes} error={err("uff_nodes")} maxLength={100000} />
          </div>
          {unknownFields.length > 0 && (
            <ul className="field-error" role="alert" data-testid="tf-errors">
              {unknownFields.map((k) => (
                <li key={k}>
                  <code>{k}</code>: {fieldErrors(problemOf(error))[k]}
                </li>
              ))}
            </ul>
          )}
          {error && Object.keys(fieldErrors(problemOf(error))).length === 0 ? <ProblemMessage error={error} compact /> : null}
          <button type="submit" className="button-primary" disabled={busy}>
            {busy ? t("budget.tf.uploading") : t("budget.tf.upload")}
          </button>
        </form>
      )}
    </Section>
  );
}
