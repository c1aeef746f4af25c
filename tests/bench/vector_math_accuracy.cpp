// Accuracy of glibc's libmvec at the three widths the batch backend uses, behind the
// figures of docs/batch-backend.md ("Vector maths", "Across vector widths"): 8000
// arguments per function (exp on [-5, 5], log on (0.001, 5], sin and cos on [-50, 50]),
// how many of them differ between the 8-, 4- and 2-lane variants and from libm, and the
// largest distance in ulp from the correctly rounded long double value. Not part of the
// build (it needs an AVX-512 CPU):
//
//   g++ -O2 -mavx512f -mavx2 -mfma tests/bench/vector_math_accuracy.cpp -o /tmp/vector_math_accuracy -lmvec -lm
//   /tmp/vector_math_accuracy
#include <immintrin.h>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdint>
#include <random>
extern "C" {
__m512d _ZGVeN8v_exp(__m512d); __m512d _ZGVeN8v_log(__m512d); __m512d _ZGVeN8v_sin(__m512d); __m512d _ZGVeN8v_cos(__m512d);
__m256d _ZGVdN4v_exp(__m256d); __m256d _ZGVdN4v_log(__m256d); __m256d _ZGVdN4v_sin(__m256d); __m256d _ZGVdN4v_cos(__m256d);
__m128d _ZGVbN2v_exp(__m128d); __m128d _ZGVbN2v_log(__m128d); __m128d _ZGVbN2v_sin(__m128d); __m128d _ZGVbN2v_cos(__m128d);
}
int64_t ord(double x){int64_t i; memcpy(&i,&x,8); return i<0? INT64_MIN - i : i;}
int64_t ulps(double a,double b){ int64_t d=ord(a)-ord(b); return d<0?-d:d; }
int main(){
  const int N=8000; std::mt19937_64 g(1); std::uniform_real_distribution<double> U(-5,5);
  alignas(64) double x[N], e[N], d[N], b[N];
  const char* names[4]={"exp","log","sin","cos"};
  for(int f=0;f<4;++f){
    for(int i=0;i<N;++i){ double u=U(g); x[i]= f==1? std::fabs(u)+1e-3 : (f>=2? 10*u : u); }
    for(int i=0;i<N;i+=8){ __m512d v=_mm512_load_pd(x+i); __m512d r= f==0?_ZGVeN8v_exp(v): f==1?_ZGVeN8v_log(v): f==2?_ZGVeN8v_sin(v):_ZGVeN8v_cos(v); _mm512_store_pd(e+i,r);}
    for(int i=0;i<N;i+=4){ __m256d v=_mm256_load_pd(x+i); __m256d r= f==0?_ZGVdN4v_exp(v): f==1?_ZGVdN4v_log(v): f==2?_ZGVdN4v_sin(v):_ZGVdN4v_cos(v); _mm256_store_pd(d+i,r);}
    for(int i=0;i<N;i+=2){ __m128d v=_mm_load_pd(x+i); __m128d r= f==0?_ZGVbN2v_exp(v): f==1?_ZGVbN2v_log(v): f==2?_ZGVbN2v_sin(v):_ZGVbN2v_cos(v); _mm_store_pd(b+i,r);}
    int ed=0,eb=0,el=0; int64_t me=0,md=0,mb=0;
    for(int i=0;i<N;++i){ double l= f==0?std::exp(x[i]): f==1?std::log(x[i]): f==2?std::sin(x[i]):std::cos(x[i]);
      // libm vs long double reference
      long double ref = f==0?expl(x[i]): f==1?logl(x[i]): f==2?sinl(x[i]):cosl(x[i]);
      double rd=(double)ref;
      if(e[i]!=d[i]) ++ed; if(e[i]!=b[i]) ++eb; if(e[i]!=l) ++el;
      me=std::max(me,ulps(e[i],rd)); md=std::max(md,ulps(d[i],rd)); mb=std::max(mb,ulps(b[i],rd));}
    printf("%s: avx512!=avx2 %d, avx512!=sse %d, avx512!=libm %d of %d; max ulp vs rounded ref: avx512 %ld avx2 %ld sse %ld\n",names[f],ed,eb,el,N,me,md,mb);
  }
}
