/* Signal analysis: statistics, running RMS, windowed amplitude spectrum, peaks, band RMS,
 * Butterworth filters (bilinear transform, second-order sections), Welch PSD. GSL mixed-radix FFT. */
#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fft_real.h>

#include "core/internal.h"
#include "core/numerics.h"
#include "vtgear/signal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static int check_x(vtg_context *ctx, const char *fn, const double *x, size_t n, size_t nmin)
{
  int rc = vtg__check_ptr(ctx, x, fn, "x");
  if (rc) return rc;
  if (n < nmin) return vtg__fail(ctx, VTG_E_DIM, "%s: n = %zu samples, needs >= %zu", fn, n, nmin);
  return vtg__check_finite_array(ctx, x, n, fn, "x");
}

static int check_fs(vtg_context *ctx, const char *fn, double fs)
{
  if (!isfinite(fs) || !(fs > 0.0)) return vtg__fail(ctx, VTG_E_RANGE, "%s: fs = %g Hz must be > 0", fn, fs);
  return VTG_OK;
}

int vtg_signal_stats(vtg_context *ctx, const double *x, size_t n, double *mean, double *rms, double *min, double *max)
{
  static const char *fn = "vtg_signal_stats";
  VTG__REQUIRE_CTX(ctx);
  int rc = check_x(ctx, fn, x, n, 1);
  if (rc) return rc;
  vtg__stats st;
  vtg__stats_strided(x, n, 1, &st);
  if (mean) *mean = vtg__stats_mean(&st);
  if (rms) *rms = vtg__stats_rms(&st);
  if (min) *min = st.min;
  if (max) *max = st.max;
  return VTG_OK;
}

int vtg_signal_running_rms(vtg_context *ctx, const double *x, size_t n, size_t window, double *out)
{
  static const char *fn = "vtg_signal_running_rms";
  VTG__REQUIRE_CTX(ctx);
  int rc = check_x(ctx, fn, x, n, 1);
  if (!rc) rc = vtg__check_ptr(ctx, out, fn, "out");
  if (rc) return rc;
  if (window == 0) return vtg__fail(ctx, VTG_E_RANGE, "%s: window = 0 samples", fn);
  size_t w = window < n ? window : n;
  double *ring = vtg__calloc(ctx, w, sizeof(double)); /* squares of the last w samples (out may alias x) */
  if (!ring) return VTG_E_NOMEM;
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    double sq = x[i] * x[i];
    size_t slot = i % w;
    if (i >= w) sum -= ring[slot];
    ring[slot] = sq;
    sum += sq;
    if (sum < 0.0) sum = 0.0; /* round-off of the running difference */
    size_t cnt = i + 1 < window ? i + 1 : window;
    if (cnt > w) cnt = w;
    out[i] = sqrt(sum / (double)cnt);
  }
  vtg__free(ring);
  return VTG_OK;
}

size_t vtg_signal_spectrum_size(size_t n) { return n / 2 + 1; }

/* Periodic windows (denominator n, the DFT-even form used for spectra). Flat-top: the 5-term
 * coefficients of Matlab flattopwin / scipy.signal.windows.flattop (D'Antona & Ferrero 2006). */
static double window_value(int window, size_t k, size_t n)
{
  double x = 2.0 * M_PI * (double)k / (double)n;
  switch (window) {
  case VTG_WINDOW_HANN: return 0.5 - 0.5 * cos(x);
  case VTG_WINDOW_FLATTOP:
    return 0.21557895 - 0.41663158 * cos(x) + 0.277263158 * cos(2 * x) - 0.083578947 * cos(3 * x) +
           0.006947368 * cos(4 * x);
  default: return 1.0;
  }
}

static int check_window(vtg_context *ctx, const char *fn, int window)
{
  if (window < VTG_WINDOW_RECT || window > VTG_WINDOW_FLATTOP)
    return vtg__fail(ctx, VTG_E_RANGE, "%s: window = %d is not VTG_WINDOW_RECT/HANN/FLATTOP (0..2)", fn, window);
  return VTG_OK;
}

/* In-place real FFT of n samples (GSL mixed radix, half-complex output). */
static int real_fft(vtg_context *ctx, const char *fn, double *data, size_t n)
{
  vtg__gsl_quiet();
  gsl_fft_real_wavetable *wt = gsl_fft_real_wavetable_alloc(n);
  gsl_fft_real_workspace *ws = gsl_fft_real_workspace_alloc(n);
  int rc = VTG_OK;
  if (!wt || !ws) rc = vtg__fail(ctx, VTG_E_NOMEM, "%s: FFT workspace for n = %zu", fn, n);
  else if (gsl_fft_real_transform(data, 1, n, wt, ws) != GSL_SUCCESS)
    rc = vtg__fail(ctx, VTG_E_NUMERIC, "%s: GSL FFT failed for n = %zu", fn, n);
  if (wt) gsl_fft_real_wavetable_free(wt);
  if (ws) gsl_fft_real_workspace_free(ws);
  return rc;
}

/* |X_k|^2 of a half-complex array, k = 0..n/2 */
static double hc_power(const double *d, size_t n, size_t k)
{
  if (k == 0) return d[0] * d[0];
  if (n % 2 == 0 && k == n / 2) return d[n - 1] * d[n - 1];
  double re = d[2 * k - 1], im = d[2 * k];
  return re * re + im * im;
}

int vtg_signal_amplitude_spectrum(vtg_context *ctx, const double *x, size_t n, double fs, int window, double *freq,
                                  double *amp)
{
  static const char *fn = "vtg_signal_amplitude_spectrum";
  VTG__REQUIRE_CTX(ctx);
  int rc = check_x(ctx, fn, x, n, 2);
  if (!rc) rc = check_fs(ctx, fn, fs);
  if (!rc) rc = check_window(ctx, fn, window);
  if (!rc) rc = vtg__check_ptr(ctx, amp, fn, "amp");
  if (rc) return rc;
  double *d = vtg__calloc(ctx, n, sizeof(double));
  if (!d) return VTG_E_NOMEM;
  double sw = 0.0;
  for (size_t k = 0; k < n; ++k) {
    double w = window_value(window, k, n);
    sw += w;
    d[k] = w * x[k];
  }
  rc = real_fft(ctx, fn, d, n);
  if (!rc) {
    size_t m = n / 2 + 1;
    for (size_t k = 0; k < m; ++k) {
      /* one-sided: a sine of amplitude A gives |X_k| = A sum(w) / 2; the coherent gain sum(w)/n is divided out */
      int single = (k == 0) || (n % 2 == 0 && k == n / 2);
      amp[k] = (single ? 1.0 : 2.0) * sqrt(hc_power(d, n, k)) / sw;
      if (freq) freq[k] = (double)k * fs / (double)n;
    }
  }
  vtg__free(d);
  return rc;
}

int vtg_signal_find_peaks(vtg_context *ctx, const double *amp, size_t n, double threshold, size_t max_peaks,
                          size_t *idx, size_t *n_found)
{
  static const char *fn = "vtg_signal_find_peaks";
  VTG__REQUIRE_CTX(ctx);
  int rc = vtg__check_ptr(ctx, amp, fn, "amp");
  if (!rc) rc = vtg__check_ptr(ctx, n_found, fn, "n_found");
  if (!rc && max_peaks) rc = vtg__check_ptr(ctx, idx, fn, "idx");
  if (rc) return rc;
  *n_found = 0;
  if (n == 0) return vtg__fail(ctx, VTG_E_DIM, "%s: n = 0", fn);
  size_t found = 0;
  for (size_t k = 0; k < n; ++k) {
    double a = amp[k];
    if (!(a >= threshold)) continue;
    int peak;
    if (n == 1) peak = 1;
    else if (k == 0) peak = a > amp[1];
    else if (k == n - 1) peak = a > amp[n - 2];
    else peak = a > amp[k - 1] && a >= amp[k + 1];
    if (!peak || max_peaks == 0) continue;
    /* insert into the sorted list (largest first), keep at most max_peaks */
    size_t pos = found;
    while (pos > 0 && amp[idx[pos - 1]] < a) --pos;
    if (pos >= max_peaks) continue;
    size_t last = found < max_peaks ? found : max_peaks - 1;
    for (size_t j = last; j > pos; --j) idx[j] = idx[j - 1];
    idx[pos] = k;
    if (found < max_peaks) ++found;
  }
  *n_found = found;
  return VTG_OK;
}

int vtg_signal_band_rms(vtg_context *ctx, const double *x, size_t n, double fs, double f_lo, double f_hi, double *rms)
{
  static const char *fn = "vtg_signal_band_rms";
  VTG__REQUIRE_CTX(ctx);
  int rc = check_x(ctx, fn, x, n, 2);
  if (!rc) rc = check_fs(ctx, fn, fs);
  if (!rc) rc = vtg__check_ptr(ctx, rms, fn, "rms");
  if (rc) return rc;
  if (!(f_lo >= 0.0) || !(f_hi >= f_lo) || !isfinite(f_hi))
    return vtg__fail(ctx, VTG_E_RANGE, "%s: band [%g, %g] Hz must satisfy 0 <= f_lo <= f_hi", fn, f_lo, f_hi);
  double *d = vtg__calloc(ctx, n, sizeof(double));
  if (!d) return VTG_E_NOMEM;
  memcpy(d, x, n * sizeof(double));
  rc = real_fft(ctx, fn, d, n);
  if (!rc) {
    /* Parseval: mean(x^2) = (1/n^2) sum_k |X_k|^2 over all n lines; one-sided lines count twice */
    double s = 0.0;
    for (size_t k = 0; k <= n / 2; ++k) {
      double f = (double)k * fs / (double)n;
      if (f < f_lo || f > f_hi) continue;
      int single = (k == 0) || (n % 2 == 0 && k == n / 2);
      s += (single ? 1.0 : 2.0) * hc_power(d, n, k);
    }
    *rms = sqrt(s) / (double)n;
  }
  vtg__free(d);
  return rc;
}

/* ---- Butterworth ---- */

typedef struct sos {
  double b0, b1, b2, a1, a2; /* a0 = 1 */
} sos;

/* Second-order (or first-order, when first != 0) sections of a digital Butterworth low- or high-pass of
 * the given order by the bilinear transform s = K (1 - z^-1) / (1 + z^-1), K = 2 fs, with the cut-off
 * pre-warped to Wc = K tan(pi fc / fs). Analog poles Wc exp(i pi (2k + N - 1) / (2N)), k = 1..N
 * (Butterworth 1930; e.g. Oppenheim & Schafer, Discrete-Time Signal Processing, 3rd ed., ch. 7). */
static size_t design(int highpass, int order, double fc, double fs, sos *out)
{
  double K = 2.0 * fs, W = K * tan(M_PI * fc / fs);
  size_t ns = 0;
  for (int k = 1; k <= order / 2; ++k) {
    double a = 2.0 * sin(M_PI * (2.0 * k - 1.0) / (2.0 * order)); /* -2 Re(p_k) */
    double d0 = K * K + a * W * K + W * W, d1 = 2.0 * (W * W - K * K), d2 = K * K - a * W * K + W * W;
    sos s;
    if (highpass) {
      s.b0 = K * K / d0;
      s.b1 = -2.0 * K * K / d0;
      s.b2 = K * K / d0;
    } else {
      s.b0 = W * W / d0;
      s.b1 = 2.0 * W * W / d0;
      s.b2 = W * W / d0;
    }
    s.a1 = d1 / d0;
    s.a2 = d2 / d0;
    out[ns++] = s;
  }
  if (order % 2) {
    double d0 = K + W, d1 = W - K;
    sos s;
    if (highpass) {
      s.b0 = K / d0;
      s.b1 = -K / d0;
    } else {
      s.b0 = W / d0;
      s.b1 = W / d0;
    }
    s.b2 = 0.0;
    s.a1 = d1 / d0;
    s.a2 = 0.0;
    out[ns++] = s;
  }
  return ns;
}

/* Filter y[0..n) in place through the cascade (direct form II transposed). steady != 0 starts every
 * section in the steady state of a constant input equal to y[0] (as scipy's lfilter_zi). */
static void run_cascade(const sos *s, size_t ns, double *y, size_t n, int steady)
{
  for (size_t j = 0; j < ns; ++j) {
    double z1 = 0.0, z2 = 0.0;
    if (steady && n) {
      double x0 = y[0];
      double G = (s[j].b0 + s[j].b1 + s[j].b2) / (1.0 + s[j].a1 + s[j].a2);
      z1 = (G - s[j].b0) * x0;
      z2 = (s[j].b2 - s[j].a2 * G) * x0;
    }
    for (size_t i = 0; i < n; ++i) {
      double x = y[i];
      double out = s[j].b0 * x + z1;
      z1 = s[j].b1 * x - s[j].a1 * out + z2;
      z2 = s[j].b2 * x - s[j].a2 * out;
      y[i] = out;
    }
  }
}

int vtg_signal_butterworth(vtg_context *ctx, const double *x, size_t n, double fs, int type, int order, double f1,
                           double f2, int zero_phase, double *out)
{
  static const char *fn = "vtg_signal_butterworth";
  VTG__REQUIRE_CTX(ctx);
  int rc = check_x(ctx, fn, x, n, 1);
  if (!rc) rc = check_fs(ctx, fn, fs);
  if (!rc) rc = vtg__check_ptr(ctx, out, fn, "out");
  if (rc) return rc;
  if (order < 1 || order > 16) return vtg__fail(ctx, VTG_E_RANGE, "%s: order = %d outside 1..16", fn, order);
  if (type < VTG_FILTER_LOWPASS || type > VTG_FILTER_BANDPASS)
    return vtg__fail(ctx, VTG_E_RANGE, "%s: type = %d is not VTG_FILTER_LOWPASS/HIGHPASS/BANDPASS", fn, type);
  double nyq = 0.5 * fs;
  if (!(f1 > 0.0 && f1 < nyq))
    return vtg__fail(ctx, VTG_E_RANGE, "%s: f1 = %g Hz must lie in (0, fs/2 = %g)", fn, f1, nyq);
  if (type == VTG_FILTER_BANDPASS && !(f2 > f1 && f2 < nyq))
    return vtg__fail(ctx, VTG_E_RANGE, "%s: f2 = %g Hz must lie in (f1 = %g, fs/2 = %g)", fn, f2, f1, nyq);
  sos s[18];
  size_t ns = 0;
  if (type == VTG_FILTER_LOWPASS) ns = design(0, order, f1, fs, s);
  else if (type == VTG_FILTER_HIGHPASS) ns = design(1, order, f1, fs, s);
  else {
    ns = design(1, order, f1, fs, s);
    ns += design(0, order, f2, fs, s + ns);
  }
  if (!zero_phase) {
    if (out != x) memcpy(out, x, n * sizeof(double));
    run_cascade(s, ns, out, n, 0);
    return VTG_OK;
  }
  /* forward-backward with odd-reflection padding (as scipy.signal.filtfilt, padlen 3 (2N + 1)) */
  size_t pad = (size_t)(3 * (2 * order + 1));
  if (pad > n - 1) pad = n - 1;
  size_t m = n + 2 * pad;
  double *y = vtg__calloc(ctx, m, sizeof(double));
  if (!y) return VTG_E_NOMEM;
  for (size_t i = 0; i < pad; ++i) {
    y[i] = 2.0 * x[0] - x[pad - i];
    y[pad + n + i] = 2.0 * x[n - 1] - x[n - 2 - i];
  }
  memcpy(y + pad, x, n * sizeof(double));
  run_cascade(s, ns, y, m, 1);
  for (size_t i = 0; i < m / 2; ++i) {
    double t = y[i];
    y[i] = y[m - 1 - i];
    y[m - 1 - i] = t;
  }
  run_cascade(s, ns, y, m, 1);
  for (size_t i = 0; i < n; ++i) out[i] = y[m - 1 - pad - i];
  vtg__free(y);
  return VTG_OK;
}

int vtg_signal_welch_psd(vtg_context *ctx, const double *x, size_t n, double fs, size_t segment, size_t overlap,
                         int window, double *freq, double *psd)
{
  static const char *fn = "vtg_signal_welch_psd";
  VTG__REQUIRE_CTX(ctx);
  int rc = check_x(ctx, fn, x, n, 2);
  if (!rc) rc = check_fs(ctx, fn, fs);
  if (!rc) rc = check_window(ctx, fn, window);
  if (!rc) rc = vtg__check_ptr(ctx, psd, fn, "psd");
  if (rc) return rc;
  if (segment < 2 || segment > n)
    return vtg__fail(ctx, VTG_E_DIM, "%s: segment = %zu samples must lie in 2..n = %zu", fn, segment, n);
  if (overlap >= segment)
    return vtg__fail(ctx, VTG_E_RANGE, "%s: overlap = %zu must be < segment = %zu", fn, overlap, segment);
  double *d = vtg__calloc(ctx, segment, sizeof(double));
  double *w = vtg__calloc(ctx, segment, sizeof(double));
  if (!d || !w) {
    vtg__free(d);
    vtg__free(w);
    return VTG_E_NOMEM;
  }
  double s2 = 0.0;
  for (size_t k = 0; k < segment; ++k) {
    w[k] = window_value(window, k, segment);
    s2 += w[k] * w[k];
  }
  size_t m = segment / 2 + 1, step = segment - overlap, nseg = 0;
  for (size_t k = 0; k < m; ++k) psd[k] = 0.0;
  for (size_t start = 0; start + segment <= n && !rc; start += step) {
    double mean = 0.0;
    for (size_t k = 0; k < segment; ++k) mean += x[start + k];
    mean /= (double)segment;
    for (size_t k = 0; k < segment; ++k) d[k] = w[k] * (x[start + k] - mean);
    rc = real_fft(ctx, fn, d, segment);
    if (rc) break;
    for (size_t k = 0; k < m; ++k) psd[k] += hc_power(d, segment, k);
    ++nseg;
  }
  if (!rc) {
    for (size_t k = 0; k < m; ++k) {
      int single = (k == 0) || (segment % 2 == 0 && k == segment / 2);
      psd[k] *= (single ? 1.0 : 2.0) / (fs * s2 * (double)nseg);
      if (freq) freq[k] = (double)k * fs / (double)segment;
    }
  }
  vtg__free(d);
  vtg__free(w);
  return rc;
}
