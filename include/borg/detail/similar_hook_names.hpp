// borg/detail/similar_hook_names.hpp - the misspellings people make from each hook
// name (update, on_start, on_stop), as one X-macro per hook: X(name).
// Written by scripts/similar_hook_names.py; do not edit (the test
// similar_hook_names checks that this file is what the script writes).
#pragma once

// 58 names
#define BORG_DETAIL_NAMES_SIMILAR_TO_UPDATE(X) \
    X(Update) X(hpdate) X(ipdate) X(jpdate) X(kpdate) X(pdate) X(pudate) X(uPdate) X(u_pdate) X(udate) \
    X(udpate) X(uldate) X(uodate) X(upDate) X(up_date) X(upadte) X(upate) X(upcate) X(updAte) X(upd_ate) \
    X(updaTe) X(upda_te) X(updaate) X(updae) X(updaet) X(updafe) X(updage) X(updahe) X(updare) X(updat) \
    X(updatE) X(updat_e) X(updatd) X(updatee) X(updatf) X(updatr) X(updats) X(updatte) X(updatw) X(updaye) \
    X(upddate) X(updqte) X(updste) X(updtae) X(updte) X(updwte) X(updxte) X(updzte) X(upeate) X(upfate) \
    X(uppdate) X(uprate) X(upsate) X(upvate) X(upwate) X(upxate) X(uupdate) X(ypdate)

// 74 names
#define BORG_DETAIL_NAMES_SIMILAR_TO_ON_START(X) \
    X(OnStart) X(On_Start) X(On_start) X(in_start) X(kn_start) X(ln_start) X(n_start) X(no_start) X(oN_start) \
    X(o_n_start) X(o_nstart) X(o_start) X(ob_start) X(og_start) X(oh_start) X(oj_start) X(om_start) \
    X(onStart) X(on_Start) X(on_atart) X(on_ctart) X(on_dtart) X(on_etart) X(on_qtart) X(on_sTart) \
    X(on_s_tart) X(on_sart) X(on_satrt) X(on_sfart) X(on_sgart) X(on_shart) X(on_srart) X(on_sstart) \
    X(on_stArt) X(on_st_art) X(on_staRt) X(on_sta_rt) X(on_staart) X(on_stadt) X(on_staet) X(on_staft) \
    X(on_stagt) X(on_star) X(on_starT) X(on_star_t) X(on_starf) X(on_starg) X(on_starh) X(on_starr) \
    X(on_starrt) X(on_startt) X(on_stary) X(on_stat) X(on_statr) X(on_statt) X(on_stqrt) X(on_strat) \
    X(on_strt) X(on_stsrt) X(on_sttart) X(on_stwrt) X(on_stxrt) X(on_stzrt) X(on_syart) X(on_tart) \
    X(on_tsart) X(on_wtart) X(on_xtart) X(on_ztart) X(onn_start) X(ons_tart) X(onstart) X(oon_start) \
    X(pn_start)

// 60 names
#define BORG_DETAIL_NAMES_SIMILAR_TO_ON_STOP(X) \
    X(OnStop) X(On_Stop) X(On_stop) X(in_stop) X(kn_stop) X(ln_stop) X(n_stop) X(no_stop) X(oN_stop) \
    X(o_n_stop) X(o_nstop) X(o_stop) X(ob_stop) X(og_stop) X(oh_stop) X(oj_stop) X(om_stop) X(onStop) \
    X(on_Stop) X(on_atop) X(on_ctop) X(on_dtop) X(on_etop) X(on_qtop) X(on_sTop) X(on_s_top) X(on_sfop) \
    X(on_sgop) X(on_shop) X(on_sop) X(on_sotp) X(on_srop) X(on_sstop) X(on_stOp) X(on_st_op) X(on_stip) \
    X(on_stkp) X(on_stlp) X(on_sto) X(on_stoP) X(on_sto_p) X(on_stol) X(on_stoo) X(on_stoop) X(on_stopp) \
    X(on_stp) X(on_stpo) X(on_stpp) X(on_sttop) X(on_syop) X(on_top) X(on_tsop) X(on_wtop) X(on_xtop) \
    X(on_ztop) X(onn_stop) X(ons_top) X(onstop) X(oon_stop) X(pn_stop)
