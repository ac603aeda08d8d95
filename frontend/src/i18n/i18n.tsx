/**
 * English and Japanese interface text. ``t("key", {name: …})`` looks a message up in the current
 * language and fills ``{name}`` placeholders; the choice is kept in localStorage and set on <html lang>.
 */
import { createContext, useCallback, useContext, useEffect, useMemo, useState, type ReactNode } from "react";
import { en, ja, type MessageKey } from "./messages";
import { setRequestLanguage } from "../api/http";

export type Lang = "en" | "ja";

export const LANGUAGES: { code: Lang; label: string }[] = [
  { code: "en", label: "English" },
  { code: "ja", label: "日本語" },
];

const CATALOGUES: Record<Lang, Record<MessageKey, string>> = { en, ja };

/** Number and date formatting locale of each interface language. */
export const LOCALES: Record<Lang, string> = { en: "en-GB", ja: "ja-JP" };

export type Params = Record<string, string | number>;

export function isMessageKey(key: string): key is MessageKey {
  return Object.prototype.hasOwnProperty.call(en, key);
}

/** The message in ``lang`` with ``{placeholders}`` filled; an unknown placeholder stays visible. */
export function translate(lang: Lang, key: MessageKey, params?: Params): string {
  const text = CATALOGUES[lang][key] ?? en[key] ?? key;
  if (!params) return text;
  return text.replace(/\{(\w+)\}/g, (whole, name: string) => (name in params ? String(params[name]) : whole));
}

/** The label of an enumerated value (``kind.reaction_wheel``); the raw value when there is none. */
export function translateValue(lang: Lang, prefix: string, value: string | null | undefined): string {
  if (value === null || value === undefined || value === "") return "—";
  const key = `${prefix}.${value}`;
  return isMessageKey(key) ? translate(lang, key) : value;
}

export const STORAGE_KEY = "dmhub.lang";

export function initialLanguage(stored: string | null, browser: string | undefined): Lang {
  if (stored === "en" || stored === "ja") return stored;
  return browser?.toLowerCase().startsWith("ja") ? "ja" : "en";
}

export interface I18n {
  lang: Lang;
  locale: string;
  setLang: (lang: Lang) => void;
  t: (key: MessageKey, params?: Params) => string;
  label: (prefix: string, value: string | null | undefined) => string;
}

const I18nContext = createContext<I18n | null>(null);

function readStored(): string | null {
  try {
    return localStorage.getItem(STORAGE_KEY);
  } catch {
    return null;
  }
}

export function I18nProvider({ children }: { children: ReactNode }) {
  const [lang, setLangState] = useState<Lang>(() => initialLanguage(readStored(), navigator.language));
  const setLang = useCallback((next: Lang) => {
    setLangState(next);
    try {
      localStorage.setItem(STORAGE_KEY, next);
    } catch {
      /* private mode: the choice lasts for this page only */
    }
  }, []);
  // every request from now on says the language (and the figure and document routes get ``lang``);
  // set during render so the children's first requests already carry it
  setRequestLanguage(lang);
  useEffect(() => {
    document.documentElement.lang = lang;
  }, [lang]);
  const value = useMemo<I18n>(
    () => ({
      lang,
      locale: LOCALES[lang],
      setLang,
      t: (key, params) => translate(lang, key, params),
      label: (prefix, v) => translateValue(lang, prefix, v),
    }),
    [lang, setLang],
  );
  return <I18nContext.Provider value={value}>{children}</I18nContext.Provider>;
}

/** The interface language, or null outside the provider (hooks that only add it to their deps). */
export function useLang(): Lang | null {
  return useContext(I18nContext)?.lang ?? null;
}

export function useI18n(): I18n {
  const ctx = useContext(I18nContext);
  if (!ctx) throw new Error("useI18n outside I18nProvider");
  return ctx;
}
