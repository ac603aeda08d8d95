/** Errors in the words of the form (issue #19 item 5): the field a problem's ``errors[].loc`` concerns,
 *  by its label, and a ``detail`` without API paths. */
import { describe, expect, it } from "vitest";
import { fieldLabel } from "../i18n/labels";
import { fieldErrors, locLabel, plainDetail, type Problem } from "./problem";

const en = (f: string) => fieldLabel("en", f);
const ja = (f: string) => fieldLabel("ja", f);

describe("errors mapped to the fields they concern", () => {
  it("names the field by its label, never the API path", () => {
    expect(locLabel(["body", "params", "analysis_id"], en)).toBe("Analysis");
    expect(locLabel(["body", "params", "analysis_id"], ja)).toBe("解析");
    expect(locLabel(["query", "fs_hz"], en)).toBe("Sample rate");
    expect(locLabel(["body", "channels", 2, "unit"], en)).toBe("Channels 3 › Unit");
    expect(locLabel(["body", "properties", "wheel", "speed_max_rpm"], en)).toBe("Highest speed");
  });

  it("takes the API paths out of the detail, once", () => {
    const errors = [{ loc: ["body", "params", "analysis_id"], msg: "no analysis 42 in this project" }];
    const detail = "body.params.analysis_id: no analysis 42 in this project";
    const plain = plainDetail(detail, errors, en);
    expect(plain).toBe("Analysis: no analysis 42 in this project");
    expect(plain).not.toMatch(/body|params|analysis_id/);
    expect(plainDetail("params.fs_hz must be positive", [{ loc: ["body", "params", "fs_hz"], msg: "x" }], ja)).toBe("サンプリング周波数 must be positive");
    expect(plainDetail("see query.f_min_hz and body.channels[1].unit", undefined, en)).toBe("see Lowest frequency and Channels 2 › Unit");
  });

  it("keys form errors by the field (what the forms put under their inputs)", () => {
    const p: Problem = { type: "about:blank", title: "Unprocessable", status: 422, errors: [{ loc: ["body", "fs_hz"], msg: "Value error, must be > 0" }] };
    expect(fieldErrors(p)).toEqual({ fs_hz: "must be > 0" });
  });
});
