/** Building blocks shared by the views: loading, problems, labelled fields, breadcrumbs. */
import { useCallback, useEffect, useId, useRef, useState, type ReactNode, type SelectHTMLAttributes } from "react";
import { ApiError, NetworkError, locLabel, plainDetail, type Problem } from "../api/problem";
import { fieldLabel } from "../i18n/labels";
import { useI18n, useLang } from "../i18n/i18n";
import { prettyUnit } from "../format/units";
import { Link, routePath } from "../router";
import { asText } from "../format/text";

// --- loading ---------------------------------------------------------------------------------------------

export interface Loaded<T> {
  data: T | null;
  error: unknown;
  loading: boolean;
  reload: () => void;
}

/** Run ``load`` now and whenever ``deps`` change; a newer load cancels an older one. */
export function useLoad<T>(load: (signal: AbortSignal) => Promise<T>, deps: unknown[]): Loaded<T> {
  const [state, setState] = useState<{ data: T | null; error: unknown; loading: boolean }>({
    data: null,
    error: null,
    loading: true,
  });
  const [tick, setTick] = useState(0);
  // a figure or document drawn by the server is in the reader's language: load it again when it changes
  const lang = useLang();
  const loadRef = useRef(load);
  loadRef.current = load;
  useEffect(() => {
    const ctl = new AbortController();
    setState((s) => ({ ...s, loading: true, error: null }));
    loadRef
      .current(ctl.signal)
      .then((data) => {
        if (!ctl.signal.aborted) setState({ data, error: null, loading: false });
      })
      .catch((error: unknown) => {
        if (!ctl.signal.aborted) setState({ data: null, error, loading: false });
      });
    return () => ctl.abort();
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [...deps, tick, lang]);
  const reload = useCallback(() => setTick((n) => n + 1), []);
  return { ...state, reload };
}

export function Loading() {
  const { t } = useI18n();
  return (
    <p className="muted" role="status">
      {t("common.loading")}
    </p>
  );
}

// --- problems --------------------------------------------------------------------------------------------

export function problemOf(error: unknown): Problem | null {
  return error instanceof ApiError ? error.problem : null;
}

/** A problem from the server, readable: what went wrong, where (field, channel), and the request id. */
export function ProblemMessage({ error, compact = false }: { error: unknown; compact?: boolean }) {
  const { t, lang } = useI18n();
  if (!error) return null;
  if (error instanceof DOMException && error.name === "AbortError") return null;
  if (error instanceof NetworkError) {
    return (
      <div className="problem" role="alert">
        <p className="problem-title">{t("problem.network")}</p>
      </div>
    );
  }
  if (!(error instanceof ApiError)) {
    return (
      <div className="problem" role="alert">
        <p className="problem-title">{asText(error instanceof Error ? error.message : error)}</p>
      </div>
    );
  }
  const p = error.problem;
  const title = p.status === 404 ? t("problem.notFound") : p.status === 403 ? t("problem.forbidden") : p.title;
  const label = (field: string) => fieldLabel(lang, field);
  // the fields named in words, never as API paths; a detail that only repeats the one error is not shown twice
  const items = (p.errors ?? []).map((e) => ({ field: locLabel(e.loc, label), msg: e.msg.replace(/^Value error, /, "") }));
  const detail = p.detail ? plainDetail(p.detail, p.errors, label) : "";
  const repeats = items.length > 0 && items.every((e) => detail.includes(e.msg));
  return (
    <div className="problem" role="alert" data-testid="problem" data-code={p.code ?? ""}>
      <p className="problem-title">
        {title}
        {p.code && <code className="problem-code">{p.code}</code>}
      </p>
      {detail && !(repeats && items.length === 1) && <p className="problem-detail">{detail}</p>}
      {p.channel && (
        <p className="problem-channel">
          {t("problem.channel")}: <strong>{p.channel}</strong>
        </p>
      )}
      {p.errors && p.errors.length > 0 && (
        <ul className="problem-errors">
          {items.map((e, i) => (
            <li key={i}>
              {e.field ? <strong>{e.field}</strong> : null}
              {e.field ? ": " : ""}
              {e.msg}
            </li>
          ))}
        </ul>
      )}
      {!compact && p.request_id && (
        <p className="problem-request muted">
          {t("problem.requestId")}: <code>{p.request_id}</code>
        </p>
      )}
    </div>
  );
}

// --- fields ------------------------------------------------------------------------------------------------

interface FieldShell {
  label: string;
  unit?: string;
  error?: string;
  hint?: string;
  className?: string;
}

function FieldFrame({ id, label, unit, error, hint, className, children }: FieldShell & { id: string; children: ReactNode }) {
  return (
    <div className={`field ${error ? "field-invalid" : ""} ${className ?? ""}`}>
      <label htmlFor={id}>
        {label}
        {unit ? <span className="unit"> [{prettyUnit(unit)}]</span> : null}
      </label>
      {children}
      {hint && !error && (
        <p className="hint" id={`${id}-hint`}>
          {hint}
        </p>
      )}
      {error && (
        <p className="field-error" id={`${id}-error`} role="alert">
          {error}
        </p>
      )}
    </div>
  );
}

function describedBy(id: string, error?: string, hint?: string): string | undefined {
  return error ? `${id}-error` : hint ? `${id}-hint` : undefined;
}

export function TextField(
  props: FieldShell & {
    value: string;
    onChange: (v: string) => void;
    required?: boolean;
    type?: "text" | "email" | "password" | "date" | "search";
    name?: string;
    autoComplete?: string;
    placeholder?: string;
    list?: string;
    maxLength?: number;
    inputClassName?: string;
  },
) {
  const id = useId();
  const { value, onChange, required, type = "text", name, autoComplete, placeholder, list, maxLength, inputClassName, ...shell } = props;
  return (
    <FieldFrame id={id} {...shell}>
      <input
        id={id}
        className={inputClassName}
        type={type}
        name={name}
        value={value}
        required={required}
        autoComplete={autoComplete}
        placeholder={placeholder}
        list={list}
        maxLength={maxLength}
        aria-invalid={shell.error ? true : undefined}
        aria-describedby={describedBy(id, shell.error, shell.hint)}
        onChange={(e) => onChange(e.target.value)}
      />
    </FieldFrame>
  );
}

/** A number typed as text (so that "1e-3" and an empty field both work), with its unit in the label. */
export function NumberField(
  props: FieldShell & {
    value: string;
    onChange: (v: string) => void;
    required?: boolean;
    name?: string;
    min?: number;
    max?: number;
    step?: string;
  },
) {
  const id = useId();
  const { value, onChange, required, name, min, max, step, ...shell } = props;
  return (
    <FieldFrame id={id} {...shell}>
      <input
        id={id}
        type="text"
        inputMode="decimal"
        name={name}
        value={value}
        required={required}
        data-min={min}
        data-max={max}
        data-step={step}
        aria-invalid={shell.error ? true : undefined}
        aria-describedby={describedBy(id, shell.error, shell.hint)}
        onChange={(e) => onChange(e.target.value)}
      />
    </FieldFrame>
  );
}

export function SelectField(
  props: FieldShell & {
    value: string;
    onChange: (v: string) => void;
    options: { value: string; label: string }[];
    required?: boolean;
    name?: string;
  } & Omit<SelectHTMLAttributes<HTMLSelectElement>, "onChange" | "value">,
) {
  const id = useId();
  const { value, onChange, options, required, name, label, unit, error, hint, className, ...rest } = props;
  return (
    <FieldFrame id={id} label={label} unit={unit} error={error} hint={hint} className={className}>
      <select
        id={id}
        name={name}
        value={value}
        required={required}
        aria-invalid={error ? true : undefined}
        aria-describedby={describedBy(id, error, hint)}
        onChange={(e) => onChange(e.target.value)}
        {...rest}
      >
        {options.map((o) => (
          <option key={o.value} value={o.value}>
            {o.label}
          </option>
        ))}
      </select>
    </FieldFrame>
  );
}

export function TextAreaField(props: FieldShell & { value: string; onChange: (v: string) => void; rows?: number; maxLength?: number }) {
  const id = useId();
  const { value, onChange, rows = 3, maxLength, ...shell } = props;
  return (
    <FieldFrame id={id} {...shell}>
      <textarea
        maxLength={maxLength}
        id={id}
        value={value}
        rows={rows}
        aria-invalid={shell.error ? true : undefined}
        aria-describedby={describedBy(id, shell.error, shell.hint)}
        onChange={(e) => onChange(e.target.value)}
      />
    </FieldFrame>
  );
}

// --- layout ------------------------------------------------------------------------------------------------

export interface Crumb {
  label: string;
  to?: string;
}

export function Breadcrumbs({ items }: { items: Crumb[] }) {
  const { t } = useI18n();
  return (
    <nav aria-label={t("nav.breadcrumbs")} className="breadcrumbs">
      <ol>
        {items.map((c, i) => (
          <li key={i}>
            {c.to && i < items.length - 1 ? (
              <Link to={c.to}>
                <Truncated text={c.label} />
              </Link>
            ) : (
              <span aria-current="page">
                <Truncated text={c.label} />
              </span>
            )}
          </li>
        ))}
      </ol>
    </nav>
  );
}

/**
 * A name as one line, cut with "…" where it does not fit, the whole of it in the tooltip (a 200-character
 * name without spaces must not widen the page).
 */
export function Truncated({ text, className, testId }: { text: string; className?: string; testId?: string }) {
  return (
    <span className={className ? `truncate ${className}` : "truncate"} title={text} data-testid={testId}>
      {text}
    </span>
  );
}

/** The breadcrumbs of a page inside a project: Projects › the project › ``items``. */
export function ProjectBreadcrumbs({ projectId, projectName, items }: { projectId: string; projectName: string; items: Crumb[] }) {
  const { t } = useI18n();
  return <Breadcrumbs items={[{ label: t("nav.projects"), to: "/" }, { label: projectName, to: routePath({ name: "project", projectId }) }, ...items]} />;
}

/** A two-column list of labelled values. */
export function Properties({ items, testId }: { items: [string, ReactNode][]; testId?: string }) {
  return (
    <dl className="properties" data-testid={testId}>
      {items.map(([k, v], i) => (
        <div key={i} className="property">
          <dt>{k}</dt>
          <dd>{v}</dd>
        </div>
      ))}
    </dl>
  );
}

export function Placeholder({ children }: { children: ReactNode }) {
  return <span className="placeholder">{children}</span>;
}

/** Parse and check a form's number fields: the value, or a message key for the field. */
export type FieldErrors = Record<string, string>;
