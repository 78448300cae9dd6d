// The look and the self-check of autoland's HTML pages (eval/page.hpp).
#include <autoland/eval/page.hpp>

#include <openssl/evp.h>

#include <cmath>
#include <cstdio>

namespace autoland::eval {

namespace {

const char* kStyle = R"(
body{font:14px/1.45 'DejaVu Sans',sans-serif;margin:24px auto;max-width:1180px;color:#222}
h1{font-size:22px}h2{font-size:18px;margin-top:32px;border-bottom:1px solid #ccc}
table{border-collapse:collapse;margin:8px 0}td,th{border:1px solid #ccc;padding:4px 8px;text-align:right;vertical-align:top}
th{background:#f2f2f2}td:first-child,th:first-child{text-align:left}.ci{color:#666;font-size:12px}.n{color:#999;font-size:11px}
svg{background:#fff;border:1px solid #ddd;margin:4px}svg text{font-size:11px;fill:#333}svg text.t{font-size:13px;font-weight:bold}
.grid{stroke:#e4e4e4}.wh{stroke:#222;stroke-width:1.2}figure{display:inline-block;margin:6px}figcaption{font-size:12px;color:#555}
.ex{display:flex;flex-wrap:wrap;gap:6px;align-items:flex-start}.ex img{border:1px solid #ccc;display:block}
.sw{display:inline-block;width:12px;height:12px;margin-right:4px;vertical-align:middle}
)";

// The page checks itself: every figure has drawn content and every picture decoded. The result is in
// <body data-status> ("ok" or what failed), for browsers run headless by the tests.
const char* kScript = R"(
(function(){
  var errors=[];
  window.addEventListener('error',function(e){errors.push('script error: '+e.message);});
  window.addEventListener('load',function(){
    var figs=document.querySelectorAll('figure[data-figure]');
    figs.forEach(function(f){
      var svg=f.querySelector('svg'),img=f.querySelector('img');
      if(svg){if(svg.querySelectorAll('rect,polyline,circle,line').length===0)errors.push('empty figure '+f.dataset.figure);}
      else if(img){if(!(img.complete&&img.naturalWidth>0))errors.push('picture did not load: '+f.dataset.figure);}
      else errors.push('figure without content: '+f.dataset.figure);
    });
    document.body.dataset.figures=String(figs.length);
    document.body.dataset.status=errors.length?errors.join('; '):'ok';
  });
})();
)";

}  // namespace

const char* pageStyle() { return kStyle; }
const char* pageSelfCheckScript() { return kScript; }

std::string htmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string jpegDataUri(const std::vector<unsigned char>& jpeg) {
  std::string b64(4 * ((jpeg.size() + 2) / 3) + 1, '\0');
  const int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(b64.data()), jpeg.data(), static_cast<int>(jpeg.size()));
  b64.resize(static_cast<std::size_t>(n));
  return "data:image/jpeg;base64," + b64;
}

std::string formatFixed(double v, int digits) {
  if (!std::isfinite(v)) return "&ndash;";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace autoland::eval
