import { maxLengthOf } from "../../api/limits";
import { useRef, useState, type FormEvent } from "react";
import { api, apiList } from "../../api/http";
import { fieldErrors } from "../../api/problem";
import type { TokenCreated } from "../../api/types";
import { formatDateTime, parseNumber } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { Loading, NumberField, ProblemMessage, SelectField, TextField, problemOf, useLoad } from "../../ui/common";

/** Copy text to the clipboard (the Clipboard API, or a selected field and execCommand where it is missing). */
export async function copyText(text: string, field?: HTMLInputElement | null): Promise<boolean> {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    if (!field) return false;
    field.select();
    return document.execCommand?.("copy") ?? false;
  }
}

/** The caller's personal API tokens: list, create (the secret is shown once), revoke. */
export function TokensPage() {
  const { t, label, locale } = useI18n();
  const tokens = useLoad((signal) => apiList("/api/v1/me/tokens", { signal }), []);
  const [name, setName] = useState("");
  const [scope, setScope] = useState<"read" | "read-write">("read");
  const [days, setDays] = useState("90");
  const [created, setCreated] = useState<TokenCreated | null>(null);
  const [copied, setCopied] = useState(false);
  const [error, setError] = useState<unknown>(null);
  const [busy, setBusy] = useState(false);
  const secretRef = useRef<HTMLInputElement>(null);

  const daysValue = parseNumber(days);
  const daysError = typeof daysValue === "number" && Number.isInteger(daysValue) && daysValue >= 1 && daysValue <= 366 ? undefined : t("tokens.daysRange");
  const serverErrors = fieldErrors(problemOf(error));

  const create = async (e: FormEvent) => {
    e.preventDefault();
    if (daysError || !name.trim()) return;
    setBusy(true);
    setError(null);
    setCopied(false);
    try {
      const token = await api("post", "/api/v1/me/tokens", { body: { name: name.trim(), scope, expires_days: daysValue as number } });
      setCreated(token);
      setName("");
      tokens.reload();
    } catch (ex) {
      setError(ex);
    } finally {
      setBusy(false);
    }
  };

  const revoke = async (id: string) => {
    setError(null);
    try {
      await api("delete", "/api/v1/me/tokens/{token_id}", { path: { token_id: id } });
      if (created?.id === id) setCreated(null);
      tokens.reload();
    } catch (ex) {
      setError(ex);
    }
  };

  return (
    <section aria-labelledby="tokens-title">
      <h1 id="tokens-title">{t("tokens.title")}</h1>
      <p className="lead">{t("tokens.lead")}</p>
      <form className="card form" onSubmit={(e) => void create(e)} aria-labelledby="token-new-title">
        <h2 id="token-new-title">{t("tokens.new")}</h2>
        <div className="grid grid-3">
          <TextField label={t("tokens.name")} value={name} maxLength={maxLengthOf("TokenCreate", "name")} onChange={setName} required error={serverErrors["name"]} placeholder={t("tokens.namePlaceholder")} />
          <SelectField
            label={t("tokens.scope")}
            value={scope}
            onChange={(v) => setScope(v as "read" | "read-write")}
            options={[
              { value: "read", label: label("scope", "read") },
              { value: "read-write", label: label("scope", "read-write") },
            ]}
          />
          <NumberField label={t("tokens.expiresIn")} unit={t("tokens.days")} value={days} onChange={setDays} error={daysError ?? serverErrors["expires_days"]} />
        </div>
        <div className="actions">
          <button type="submit" className="button-primary" disabled={busy || !name.trim() || Boolean(daysError)}>
            {t("tokens.create")}
          </button>
        </div>
      </form>
      <ProblemMessage error={error} />
      {created && (
        <div className="card secret" role="status" data-testid="token-secret">
          <h2>{t("tokens.createdTitle", { name: created.name })}</h2>
          <p className="notice">{t("tokens.onlyOnce")}</p>
          <div className="secret-row">
            <label htmlFor="token-secret" className="sr-only">
              {t("tokens.secret")}
            </label>
            <input id="token-secret" ref={secretRef} readOnly value={created.secret} onFocus={(e) => e.target.select()} className="mono" />
            <button
              type="button"
              className="button-primary"
              onClick={() => void copyText(created.secret, secretRef.current).then(setCopied)}
            >
              {copied ? t("tokens.copied") : t("tokens.copy")}
            </button>
            <button type="button" onClick={() => setCreated(null)}>
              {t("tokens.done")}
            </button>
          </div>
          <p className="hint">
            {t("tokens.usage")} <code>Authorization: Bearer {created.prefix}…</code>
          </p>
        </div>
      )}
      <h2>{t("tokens.yours")}</h2>
      {tokens.loading && !tokens.data && <Loading />}
      <ProblemMessage error={tokens.error} />
      {tokens.data && tokens.data.length === 0 && <p>{t("tokens.none")}</p>}
      {tokens.data && tokens.data.length > 0 && (
        <div className="table-wrap">
          <table data-testid="tokens-table">
            <thead>
              <tr>
                <th scope="col">{t("tokens.name")}</th>
                <th scope="col">{t("tokens.scope")}</th>
                <th scope="col">{t("tokens.prefix")}</th>
                <th scope="col">{t("common.created")}</th>
                <th scope="col">{t("tokens.expires")}</th>
                <th scope="col">{t("tokens.lastUsed")}</th>
                <th scope="col">{t("tokens.status")}</th>
                <th scope="col">
                  <span className="sr-only">{t("tokens.actions")}</span>
                </th>
              </tr>
            </thead>
            <tbody>
              {tokens.data.map((tok) => (
                <tr key={tok.id} className={tok.status !== "active" ? "row-muted" : undefined}>
                  <th scope="row">{tok.name}</th>
                  <td>{label("scope", tok.scope)}</td>
                  <td>
                    <code>{tok.prefix}…</code>
                  </td>
                  <td>{formatDateTime(tok.created_at, locale)}</td>
                  <td>{formatDateTime(tok.expires_at, locale)}</td>
                  <td>{tok.last_used_at ? formatDateTime(tok.last_used_at, locale) : t("tokens.never")}</td>
                  <td>
                    <span className={`badge badge-${tok.status}`}>{label("tokenStatus", tok.status)}</span>
                  </td>
                  <td>
                    {tok.status === "active" && (
                      <button type="button" className="button-danger" onClick={() => void revoke(tok.id)} aria-label={t("tokens.revokeNamed", { name: tok.name })}>
                        {t("tokens.revoke")}
                      </button>
                    )}
                  </td>
                </tr>
              ))}
            </tbody>
          </table>
        </div>
      )}
    </section>
  );
}
