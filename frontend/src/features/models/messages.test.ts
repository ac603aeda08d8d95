import { describe, expect, it } from "vitest";
import { modelEn, modelJa } from "./messages";
import { en, ja } from "../../i18n/messages";

describe("the models' catalogue", () => {
  it("is merged into both languages, every key with its Japanese text", () => {
    for (const k of Object.keys(modelEn)) {
      expect(Object.prototype.hasOwnProperty.call(en, k), k).toBe(true);
      expect((ja as Record<string, string>)[k], k).toBe((modelJa as Record<string, string>)[k]);
    }
    expect(Object.keys(modelJa).sort()).toEqual(Object.keys(modelEn).sort());
  });

  it("uses the field's Japanese terms (DOMAIN.md §2–§3)", () => {
    expect(modelJa["models.title"]).toBe("擾乱モデル");
    expect(modelJa["document.title"]).toBe("擾乱モデル説明書");
    expect(modelJa["version.envelopes"]).toContain("擾乱要求");
    expect(modelJa["repKind.line_spectrum"]).toBe("線スペクトル");
    expect(modelJa["repKind.continuous_spectrum"]).toBe("連続スペクトル");
    expect(modelJa["modelQuantity.narrowband_rms"]).toContain("狭帯域のパワー");
    expect(modelJa["buildModel.source.waterfall"]).toBe("ウォーターフォール");
  });
});
