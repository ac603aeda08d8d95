import { describe, expect, it } from "vitest";
import { renderToStaticMarkup } from "react-dom/server";
import { blocks, MarkdownPreview } from "./markdown";

const html = (text: string) => renderToStaticMarkup(<MarkdownPreview text={text} directiveLabel={(n) => `inserted here: ${n}`} />);

describe("the editor's Markdown preview", () => {
  it("renders the usual blocks and inline marks", () => {
    expect(html("# Overview\n\nA **6 N m s** wheel, *ball* bearings, `f_k`.\n\n- one\n- two\n\n1. first\n2. second")).toBe(
      '<div class="markdown-preview"><h3>Overview</h3><p>A <strong>6 N m s</strong> wheel, <em>ball</em> bearings, <code>f_k</code>.</p><ul><li>one</li><li>two</li></ul><ol><li>first</li><li>second</li></ol></div>',
    );
  });

  it("hides guidance, shows directives as placeholders, and never passes markup or unsafe links through", () => {
    const out = html('<!-- write here -->\n{{parameters}}\n\n<script>alert(1)</script> [x](javascript:alert(1)) [ok](https://example.org)');
    expect(out).not.toContain("write here");
    expect(out).toContain('<span class="chip directive">inserted here: parameters</span>');
    expect(out).toContain("&lt;script&gt;");
    expect(out).not.toContain('href="javascript');
    expect(out).toContain('<a href="https://example.org" target="_blank" rel="noopener noreferrer">ok</a>');
  });

  it("keeps fenced code as it is", () => {
    expect(blocks("```\n**not bold**\n```")).toEqual([{ t: "code", text: "**not bold**" }]);
  });
});
