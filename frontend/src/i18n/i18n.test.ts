import { describe, expect, it } from "vitest";
import { initialLanguage, isMessageKey, translate, translateValue } from "./i18n";
import { en, ja, type MessageKey } from "./messages";

describe("catalogues", () => {
  it("have the same keys and no empty text", () => {
    expect(Object.keys(ja).sort()).toEqual(Object.keys(en).sort());
    for (const [k, v] of Object.entries(ja)) expect(v.trim(), k).not.toBe("");
  });

  it("use the same placeholders in both languages", () => {
    const names = (s: string) => [...s.matchAll(/\{(\w+)\}/g)].map((m) => m[1]).sort();
    for (const k of Object.keys(en) as MessageKey[]) expect(names(ja[k]), k).toEqual(names(en[k]));
  });

  it("use the field's Japanese terms (DOMAIN.md §2)", () => {
    expect(ja["equipment.modelState"]).toBe("擾乱モデル");
    expect(ja["runRole.background"]).toBe("バックグラウンドノイズ");
    expect(ja["method.dynamometer_6axis"]).toContain("6軸動力計");
    expect(ja["build.FM"]).toContain("フライトモデル");
    expect(ja["app.name"]).toContain("擾乱");
  });
});

describe("translate", () => {
  it("looks up the language and fills placeholders", () => {
    expect(translate("en", "nav.audit")).toBe("Audit log");
    expect(translate("ja", "nav.audit")).toBe("監査ログ");
    expect(translate("en", "mapping.unitOf", { key: "ch1" })).toBe("Unit of ch1");
    expect(translate("ja", "mapping.unitOf", { key: "ch1" })).toBe("ch1 の単位");
    expect(translate("en", "upload.sending", { pct: 50 })).toBe("50 % sent ({sent} of {total})");
  });

  it("labels enumerated values, falling back to the value itself", () => {
    expect(translateValue("en", "kind", "reaction_wheel")).toBe("Reaction wheel");
    expect(translateValue("ja", "kind", "reaction_wheel")).toBe("リアクションホイール");
    expect(translateValue("ja", "mode", "constant_speed")).toBe("定速");
    expect(translateValue("en", "kind", "warp_drive")).toBe("warp_drive");
    expect(translateValue("en", "kind", null)).toBe("—");
    expect(isMessageKey("role.supplier")).toBe(true);
    expect(isMessageKey("toString")).toBe(false);
  });
});

describe("initialLanguage", () => {
  it("prefers the stored choice, then the browser's language", () => {
    expect(initialLanguage("ja", "en-GB")).toBe("ja");
    expect(initialLanguage(null, "ja-JP")).toBe("ja");
    expect(initialLanguage(null, "de-DE")).toBe("en");
    expect(initialLanguage("xx", undefined)).toBe("en");
  });
});
