import { useState, type FormEvent } from "react";
import { api } from "../../api/http";
import type { SessionRead } from "../../api/types";
import { useI18n } from "../../i18n/i18n";
import { ProblemMessage, TextField } from "../../ui/common";

/** Sign-in with email and password: the server sets the session cookie and returns the CSRF token. */
export function SignIn({ ended, onSignedIn }: { ended: boolean; onSignedIn: (s: SessionRead) => Promise<void> }) {
  const { t } = useI18n();
  const [email, setEmail] = useState("");
  const [password, setPassword] = useState("");
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<unknown>(null);

  const submit = async (e: FormEvent) => {
    e.preventDefault();
    setBusy(true);
    setError(null);
    try {
      const session = await api("post", "/api/v1/auth/sign-in", { body: { email, password } });
      await onSignedIn(session);
    } catch (err) {
      setError(err);
    } finally {
      setBusy(false);
    }
  };

  return (
    <section className="signin" aria-labelledby="signin-title">
      <h1 id="signin-title">{t("auth.title")}</h1>
      <p className="lead">{t("app.lead")}</p>
      {ended && (
        <p className="notice" role="status">
          {t("auth.ended")}
        </p>
      )}
      <form onSubmit={submit} className="card form-narrow" aria-label={t("auth.title")}>
        <TextField label={t("auth.email")} type="email" name="email" autoComplete="username" value={email} onChange={setEmail} required />
        <TextField label={t("auth.password")} type="password" name="password" autoComplete="current-password" value={password} onChange={setPassword} required />
        <ProblemMessage error={error} compact />
        <button type="submit" className="button-primary" disabled={busy}>
          {busy ? t("auth.signingIn") : t("auth.signIn")}
        </button>
      </form>
    </section>
  );
}
