// borg/detail/one_edit_hook_names.hpp - every other name one edit away from each hook
// name (update, on_start, on_stop), as one X-macro per hook: X(name).
// Written by scripts/similar_hook_names.py; do not edit (the test
// similar_hook_names checks that this file is what the script writes).
#pragma once

// 740 names
#define BORG_DETAIL_NAMES_SIMILAR_TO_UPDATE_OTHER(X) \
    X(Apdate) X(Aupdate) X(Bpdate) X(Bupdate) X(Cpdate) X(Cupdate) X(Dpdate) X(Dupdate) X(Epdate) X(Eupdate) \
    X(Fpdate) X(Fupdate) X(Gpdate) X(Gupdate) X(Hpdate) X(Hupdate) X(Ipdate) X(Iupdate) X(Jpdate) X(Jupdate) \
    X(Kpdate) X(Kupdate) X(Lpdate) X(Lupdate) X(Mpdate) X(Mupdate) X(Npdate) X(Nupdate) X(Opdate) X(Oupdate) \
    X(Ppdate) X(Pupdate) X(Qpdate) X(Qupdate) X(Rpdate) X(Rupdate) X(Spdate) X(Supdate) X(Tpdate) X(Tupdate) \
    X(Uupdate) X(Vpdate) X(Vupdate) X(Wpdate) X(Wupdate) X(Xpdate) X(Xupdate) X(Ypdate) X(Yupdate) X(Zpdate) \
    X(Zupdate) X(_pdate) X(_update) X(apdate) X(aupdate) X(bpdate) X(bupdate) X(cpdate) X(cupdate) X(dpdate) \
    X(dupdate) X(epdate) X(eupdate) X(fpdate) X(fupdate) X(gpdate) X(gupdate) X(hupdate) X(iupdate) \
    X(jupdate) X(kupdate) X(lpdate) X(lupdate) X(mpdate) X(mupdate) X(npdate) X(nupdate) X(opdate) X(oupdate) \
    X(ppdate) X(pupdate) X(qpdate) X(qupdate) X(rpdate) X(rupdate) X(spdate) X(supdate) X(tpdate) X(tupdate) \
    X(u0date) X(u0pdate) X(u1date) X(u1pdate) X(u2date) X(u2pdate) X(u3date) X(u3pdate) X(u4date) X(u4pdate) \
    X(u5date) X(u5pdate) X(u6date) X(u6pdate) X(u7date) X(u7pdate) X(u8date) X(u8pdate) X(u9date) X(u9pdate) \
    X(uAdate) X(uApdate) X(uBdate) X(uBpdate) X(uCdate) X(uCpdate) X(uDdate) X(uDpdate) X(uEdate) X(uEpdate) \
    X(uFdate) X(uFpdate) X(uGdate) X(uGpdate) X(uHdate) X(uHpdate) X(uIdate) X(uIpdate) X(uJdate) X(uJpdate) \
    X(uKdate) X(uKpdate) X(uLdate) X(uLpdate) X(uMdate) X(uMpdate) X(uNdate) X(uNpdate) X(uOdate) X(uOpdate) \
    X(uPpdate) X(uQdate) X(uQpdate) X(uRdate) X(uRpdate) X(uSdate) X(uSpdate) X(uTdate) X(uTpdate) X(uUdate) \
    X(uUpdate) X(uVdate) X(uVpdate) X(uWdate) X(uWpdate) X(uXdate) X(uXpdate) X(uYdate) X(uYpdate) X(uZdate) \
    X(uZpdate) X(u_date) X(uadate) X(uapdate) X(ubdate) X(ubpdate) X(ucdate) X(ucpdate) X(uddate) X(udpdate) \
    X(uedate) X(uepdate) X(ufdate) X(ufpdate) X(ugdate) X(ugpdate) X(uhdate) X(uhpdate) X(uidate) X(uipdate) \
    X(ujdate) X(ujpdate) X(ukdate) X(ukpdate) X(ulpdate) X(umdate) X(umpdate) X(undate) X(unpdate) X(uopdate) \
    X(up0ate) X(up0date) X(up1ate) X(up1date) X(up2ate) X(up2date) X(up3ate) X(up3date) X(up4ate) X(up4date) \
    X(up5ate) X(up5date) X(up6ate) X(up6date) X(up7ate) X(up7date) X(up8ate) X(up8date) X(up9ate) X(up9date) \
    X(upAate) X(upAdate) X(upBate) X(upBdate) X(upCate) X(upCdate) X(upDdate) X(upEate) X(upEdate) X(upFate) \
    X(upFdate) X(upGate) X(upGdate) X(upHate) X(upHdate) X(upIate) X(upIdate) X(upJate) X(upJdate) X(upKate) \
    X(upKdate) X(upLate) X(upLdate) X(upMate) X(upMdate) X(upNate) X(upNdate) X(upOate) X(upOdate) X(upPate) \
    X(upPdate) X(upQate) X(upQdate) X(upRate) X(upRdate) X(upSate) X(upSdate) X(upTate) X(upTdate) X(upUate) \
    X(upUdate) X(upVate) X(upVdate) X(upWate) X(upWdate) X(upXate) X(upXdate) X(upYate) X(upYdate) X(upZate) \
    X(upZdate) X(up_ate) X(upaate) X(upadate) X(upbate) X(upbdate) X(upcdate) X(upd0ate) X(upd0te) X(upd1ate) \
    X(upd1te) X(upd2ate) X(upd2te) X(upd3ate) X(upd3te) X(upd4ate) X(upd4te) X(upd5ate) X(upd5te) X(upd6ate) \
    X(upd6te) X(upd7ate) X(upd7te) X(upd8ate) X(upd8te) X(upd9ate) X(upd9te) X(updAate) X(updBate) X(updBte) \
    X(updCate) X(updCte) X(updDate) X(updDte) X(updEate) X(updEte) X(updFate) X(updFte) X(updGate) X(updGte) \
    X(updHate) X(updHte) X(updIate) X(updIte) X(updJate) X(updJte) X(updKate) X(updKte) X(updLate) X(updLte) \
    X(updMate) X(updMte) X(updNate) X(updNte) X(updOate) X(updOte) X(updPate) X(updPte) X(updQate) X(updQte) \
    X(updRate) X(updRte) X(updSate) X(updSte) X(updTate) X(updTte) X(updUate) X(updUte) X(updVate) X(updVte) \
    X(updWate) X(updWte) X(updXate) X(updXte) X(updYate) X(updYte) X(updZate) X(updZte) X(upd_te) X(upda0e) \
    X(upda0te) X(upda1e) X(upda1te) X(upda2e) X(upda2te) X(upda3e) X(upda3te) X(upda4e) X(upda4te) X(upda5e) \
    X(upda5te) X(upda6e) X(upda6te) X(upda7e) X(upda7te) X(upda8e) X(upda8te) X(upda9e) X(upda9te) X(updaAe) \
    X(updaAte) X(updaBe) X(updaBte) X(updaCe) X(updaCte) X(updaDe) X(updaDte) X(updaEe) X(updaEte) X(updaFe) \
    X(updaFte) X(updaGe) X(updaGte) X(updaHe) X(updaHte) X(updaIe) X(updaIte) X(updaJe) X(updaJte) X(updaKe) \
    X(updaKte) X(updaLe) X(updaLte) X(updaMe) X(updaMte) X(updaNe) X(updaNte) X(updaOe) X(updaOte) X(updaPe) \
    X(updaPte) X(updaQe) X(updaQte) X(updaRe) X(updaRte) X(updaSe) X(updaSte) X(updaTte) X(updaUe) X(updaUte) \
    X(updaVe) X(updaVte) X(updaWe) X(updaWte) X(updaXe) X(updaXte) X(updaYe) X(updaYte) X(updaZe) X(updaZte) \
    X(upda_e) X(updaae) X(updabe) X(updabte) X(updace) X(updacte) X(updade) X(updadte) X(updaee) X(updaete) \
    X(updafte) X(updagte) X(updahte) X(updaie) X(updaite) X(updaje) X(updajte) X(updake) X(updakte) X(updale) \
    X(updalte) X(updame) X(updamte) X(updane) X(updante) X(updaoe) X(updaote) X(updape) X(updapte) X(updaqe) \
    X(updaqte) X(updarte) X(updase) X(updaste) X(updat0) X(updat0e) X(updat1) X(updat1e) X(updat2) X(updat2e) \
    X(updat3) X(updat3e) X(updat4) X(updat4e) X(updat5) X(updat5e) X(updat6) X(updat6e) X(updat7) X(updat7e) \
    X(updat8) X(updat8e) X(updat9) X(updat9e) X(updatA) X(updatAe) X(updatB) X(updatBe) X(updatC) X(updatCe) \
    X(updatD) X(updatDe) X(updatEe) X(updatF) X(updatFe) X(updatG) X(updatGe) X(updatH) X(updatHe) X(updatI) \
    X(updatIe) X(updatJ) X(updatJe) X(updatK) X(updatKe) X(updatL) X(updatLe) X(updatM) X(updatMe) X(updatN) \
    X(updatNe) X(updatO) X(updatOe) X(updatP) X(updatPe) X(updatQ) X(updatQe) X(updatR) X(updatRe) X(updatS) \
    X(updatSe) X(updatT) X(updatTe) X(updatU) X(updatUe) X(updatV) X(updatVe) X(updatW) X(updatWe) X(updatX) \
    X(updatXe) X(updatY) X(updatYe) X(updatZ) X(updatZe) X(updat_) X(updata) X(updatae) X(updatb) X(updatbe) \
    X(updatc) X(updatce) X(updatde) X(update0) X(update1) X(update2) X(update3) X(update4) X(update5) \
    X(update6) X(update7) X(update8) X(update9) X(updateA) X(updateB) X(updateC) X(updateD) X(updateE) \
    X(updateF) X(updateG) X(updateH) X(updateI) X(updateJ) X(updateK) X(updateL) X(updateM) X(updateN) \
    X(updateO) X(updateP) X(updateQ) X(updateR) X(updateS) X(updateT) X(updateU) X(updateV) X(updateW) \
    X(updateX) X(updateY) X(updateZ) X(update_) X(updatea) X(updateb) X(updatec) X(updated) X(updatef) \
    X(updateg) X(updateh) X(updatei) X(updatej) X(updatek) X(updatel) X(updatem) X(updaten) X(updateo) \
    X(updatep) X(updateq) X(updater) X(updates) X(updatet) X(updateu) X(updatev) X(updatew) X(updatex) \
    X(updatey) X(updatez) X(updatfe) X(updatg) X(updatge) X(updath) X(updathe) X(updati) X(updatie) X(updatj) \
    X(updatje) X(updatk) X(updatke) X(updatl) X(updatle) X(updatm) X(updatme) X(updatn) X(updatne) X(updato) \
    X(updatoe) X(updatp) X(updatpe) X(updatq) X(updatqe) X(updatre) X(updatse) X(updatt) X(updatu) X(updatue) \
    X(updatv) X(updatve) X(updatwe) X(updatx) X(updatxe) X(updaty) X(updatye) X(updatz) X(updatze) X(updaue) \
    X(updaute) X(updave) X(updavte) X(updawe) X(updawte) X(updaxe) X(updaxte) X(updayte) X(updaze) X(updazte) \
    X(updbate) X(updbte) X(updcate) X(updcte) X(upddte) X(updeate) X(updete) X(updfate) X(updfte) X(updgate) \
    X(updgte) X(updhate) X(updhte) X(updiate) X(updite) X(updjate) X(updjte) X(updkate) X(updkte) X(updlate) \
    X(updlte) X(updmate) X(updmte) X(updnate) X(updnte) X(updoate) X(updote) X(updpate) X(updpte) X(updqate) \
    X(updrate) X(updrte) X(updsate) X(updtate) X(updtte) X(upduate) X(updute) X(updvate) X(updvte) X(updwate) \
    X(updxate) X(updyate) X(updyte) X(updzate) X(upedate) X(upfdate) X(upgate) X(upgdate) X(uphate) \
    X(uphdate) X(upiate) X(upidate) X(upjate) X(upjdate) X(upkate) X(upkdate) X(uplate) X(upldate) X(upmate) \
    X(upmdate) X(upnate) X(upndate) X(upoate) X(upodate) X(uppate) X(upqate) X(upqdate) X(uprdate) X(upsdate) \
    X(uptate) X(uptdate) X(upuate) X(upudate) X(upvdate) X(upwdate) X(upxdate) X(upyate) X(upydate) X(upzate) \
    X(upzdate) X(uqdate) X(uqpdate) X(urdate) X(urpdate) X(usdate) X(uspdate) X(utdate) X(utpdate) X(uudate) \
    X(uvdate) X(uvpdate) X(uwdate) X(uwpdate) X(uxdate) X(uxpdate) X(uydate) X(uypdate) X(uzdate) X(uzpdate) \
    X(vpdate) X(vupdate) X(wpdate) X(wupdate) X(xpdate) X(xupdate) X(yupdate) X(zpdate) X(zupdate)

// 976 names
#define BORG_DETAIL_NAMES_SIMILAR_TO_ON_START_OTHER(X) \
    X(An_start) X(Aon_start) X(Bn_start) X(Bon_start) X(Cn_start) X(Con_start) X(Dn_start) X(Don_start) \
    X(En_start) X(Eon_start) X(Fn_start) X(Fon_start) X(Gn_start) X(Gon_start) X(Hn_start) X(Hon_start) \
    X(In_start) X(Ion_start) X(Jn_start) X(Jon_start) X(Kn_start) X(Kon_start) X(Ln_start) X(Lon_start) \
    X(Mn_start) X(Mon_start) X(Nn_start) X(Non_start) X(Oon_start) X(Pn_start) X(Pon_start) X(Qn_start) \
    X(Qon_start) X(Rn_start) X(Ron_start) X(Sn_start) X(Son_start) X(Tn_start) X(Ton_start) X(Un_start) \
    X(Uon_start) X(Vn_start) X(Von_start) X(Wn_start) X(Won_start) X(Xn_start) X(Xon_start) X(Yn_start) \
    X(Yon_start) X(Zn_start) X(Zon_start) X(_n_start) X(_on_start) X(an_start) X(aon_start) X(bn_start) \
    X(bon_start) X(cn_start) X(con_start) X(dn_start) X(don_start) X(en_start) X(eon_start) X(fn_start) \
    X(fon_start) X(gn_start) X(gon_start) X(hn_start) X(hon_start) X(ion_start) X(jn_start) X(jon_start) \
    X(kon_start) X(lon_start) X(mn_start) X(mon_start) X(nn_start) X(non_start) X(o0_start) X(o0n_start) \
    X(o1_start) X(o1n_start) X(o2_start) X(o2n_start) X(o3_start) X(o3n_start) X(o4_start) X(o4n_start) \
    X(o5_start) X(o5n_start) X(o6_start) X(o6n_start) X(o7_start) X(o7n_start) X(o8_start) X(o8n_start) \
    X(o9_start) X(o9n_start) X(oA_start) X(oAn_start) X(oB_start) X(oBn_start) X(oC_start) X(oCn_start) \
    X(oD_start) X(oDn_start) X(oE_start) X(oEn_start) X(oF_start) X(oFn_start) X(oG_start) X(oGn_start) \
    X(oH_start) X(oHn_start) X(oI_start) X(oIn_start) X(oJ_start) X(oJn_start) X(oK_start) X(oKn_start) \
    X(oL_start) X(oLn_start) X(oM_start) X(oMn_start) X(oNn_start) X(oO_start) X(oOn_start) X(oP_start) \
    X(oPn_start) X(oQ_start) X(oQn_start) X(oR_start) X(oRn_start) X(oS_start) X(oSn_start) X(oT_start) \
    X(oTn_start) X(oU_start) X(oUn_start) X(oV_start) X(oVn_start) X(oW_start) X(oWn_start) X(oX_start) \
    X(oXn_start) X(oY_start) X(oYn_start) X(oZ_start) X(oZn_start) X(oa_start) X(oan_start) X(obn_start) \
    X(oc_start) X(ocn_start) X(od_start) X(odn_start) X(oe_start) X(oen_start) X(of_start) X(ofn_start) \
    X(ogn_start) X(ohn_start) X(oi_start) X(oin_start) X(ojn_start) X(ok_start) X(okn_start) X(ol_start) \
    X(oln_start) X(omn_start) X(on0_start) X(on0start) X(on1_start) X(on1start) X(on2_start) X(on2start) \
    X(on3_start) X(on3start) X(on4_start) X(on4start) X(on5_start) X(on5start) X(on6_start) X(on6start) \
    X(on7_start) X(on7start) X(on8_start) X(on8start) X(on9_start) X(on9start) X(onA_start) X(onAstart) \
    X(onB_start) X(onBstart) X(onC_start) X(onCstart) X(onD_start) X(onDstart) X(onE_start) X(onEstart) \
    X(onF_start) X(onFstart) X(onG_start) X(onGstart) X(onH_start) X(onHstart) X(onI_start) X(onIstart) \
    X(onJ_start) X(onJstart) X(onK_start) X(onKstart) X(onL_start) X(onLstart) X(onM_start) X(onMstart) \
    X(onN_start) X(onNstart) X(onO_start) X(onOstart) X(onP_start) X(onPstart) X(onQ_start) X(onQstart) \
    X(onR_start) X(onRstart) X(onS_start) X(onSstart) X(onT_start) X(onTstart) X(onU_start) X(onUstart) \
    X(onV_start) X(onVstart) X(onW_start) X(onWstart) X(onX_start) X(onXstart) X(onY_start) X(onYstart) \
    X(onZ_start) X(onZstart) X(on_0start) X(on_0tart) X(on_1start) X(on_1tart) X(on_2start) X(on_2tart) \
    X(on_3start) X(on_3tart) X(on_4start) X(on_4tart) X(on_5start) X(on_5tart) X(on_6start) X(on_6tart) \
    X(on_7start) X(on_7tart) X(on_8start) X(on_8tart) X(on_9start) X(on_9tart) X(on_Astart) X(on_Atart) \
    X(on_Bstart) X(on_Btart) X(on_Cstart) X(on_Ctart) X(on_Dstart) X(on_Dtart) X(on_Estart) X(on_Etart) \
    X(on_Fstart) X(on_Ftart) X(on_Gstart) X(on_Gtart) X(on_Hstart) X(on_Htart) X(on_Istart) X(on_Itart) \
    X(on_Jstart) X(on_Jtart) X(on_Kstart) X(on_Ktart) X(on_Lstart) X(on_Ltart) X(on_Mstart) X(on_Mtart) \
    X(on_Nstart) X(on_Ntart) X(on_Ostart) X(on_Otart) X(on_Pstart) X(on_Ptart) X(on_Qstart) X(on_Qtart) \
    X(on_Rstart) X(on_Rtart) X(on_Sstart) X(on_Tstart) X(on_Ttart) X(on_Ustart) X(on_Utart) X(on_Vstart) \
    X(on_Vtart) X(on_Wstart) X(on_Wtart) X(on_Xstart) X(on_Xtart) X(on_Ystart) X(on_Ytart) X(on_Zstart) \
    X(on_Ztart) X(on_astart) X(on_bstart) X(on_btart) X(on_cstart) X(on_dstart) X(on_estart) X(on_fstart) \
    X(on_ftart) X(on_gstart) X(on_gtart) X(on_hstart) X(on_htart) X(on_istart) X(on_itart) X(on_jstart) \
    X(on_jtart) X(on_kstart) X(on_ktart) X(on_lstart) X(on_ltart) X(on_mstart) X(on_mtart) X(on_nstart) \
    X(on_ntart) X(on_ostart) X(on_otart) X(on_pstart) X(on_ptart) X(on_qstart) X(on_rstart) X(on_rtart) \
    X(on_s0art) X(on_s0tart) X(on_s1art) X(on_s1tart) X(on_s2art) X(on_s2tart) X(on_s3art) X(on_s3tart) \
    X(on_s4art) X(on_s4tart) X(on_s5art) X(on_s5tart) X(on_s6art) X(on_s6tart) X(on_s7art) X(on_s7tart) \
    X(on_s8art) X(on_s8tart) X(on_s9art) X(on_s9tart) X(on_sAart) X(on_sAtart) X(on_sBart) X(on_sBtart) \
    X(on_sCart) X(on_sCtart) X(on_sDart) X(on_sDtart) X(on_sEart) X(on_sEtart) X(on_sFart) X(on_sFtart) \
    X(on_sGart) X(on_sGtart) X(on_sHart) X(on_sHtart) X(on_sIart) X(on_sItart) X(on_sJart) X(on_sJtart) \
    X(on_sKart) X(on_sKtart) X(on_sLart) X(on_sLtart) X(on_sMart) X(on_sMtart) X(on_sNart) X(on_sNtart) \
    X(on_sOart) X(on_sOtart) X(on_sPart) X(on_sPtart) X(on_sQart) X(on_sQtart) X(on_sRart) X(on_sRtart) \
    X(on_sSart) X(on_sStart) X(on_sTtart) X(on_sUart) X(on_sUtart) X(on_sVart) X(on_sVtart) X(on_sWart) \
    X(on_sWtart) X(on_sXart) X(on_sXtart) X(on_sYart) X(on_sYtart) X(on_sZart) X(on_sZtart) X(on_s_art) \
    X(on_saart) X(on_satart) X(on_sbart) X(on_sbtart) X(on_scart) X(on_sctart) X(on_sdart) X(on_sdtart) \
    X(on_seart) X(on_setart) X(on_sftart) X(on_sgtart) X(on_shtart) X(on_siart) X(on_sitart) X(on_sjart) \
    X(on_sjtart) X(on_skart) X(on_sktart) X(on_slart) X(on_sltart) X(on_smart) X(on_smtart) X(on_snart) \
    X(on_sntart) X(on_soart) X(on_sotart) X(on_spart) X(on_sptart) X(on_sqart) X(on_sqtart) X(on_srtart) \
    X(on_ssart) X(on_st0art) X(on_st0rt) X(on_st1art) X(on_st1rt) X(on_st2art) X(on_st2rt) X(on_st3art) \
    X(on_st3rt) X(on_st4art) X(on_st4rt) X(on_st5art) X(on_st5rt) X(on_st6art) X(on_st6rt) X(on_st7art) \
    X(on_st7rt) X(on_st8art) X(on_st8rt) X(on_st9art) X(on_st9rt) X(on_stAart) X(on_stBart) X(on_stBrt) \
    X(on_stCart) X(on_stCrt) X(on_stDart) X(on_stDrt) X(on_stEart) X(on_stErt) X(on_stFart) X(on_stFrt) \
    X(on_stGart) X(on_stGrt) X(on_stHart) X(on_stHrt) X(on_stIart) X(on_stIrt) X(on_stJart) X(on_stJrt) \
    X(on_stKart) X(on_stKrt) X(on_stLart) X(on_stLrt) X(on_stMart) X(on_stMrt) X(on_stNart) X(on_stNrt) \
    X(on_stOart) X(on_stOrt) X(on_stPart) X(on_stPrt) X(on_stQart) X(on_stQrt) X(on_stRart) X(on_stRrt) \
    X(on_stSart) X(on_stSrt) X(on_stTart) X(on_stTrt) X(on_stUart) X(on_stUrt) X(on_stVart) X(on_stVrt) \
    X(on_stWart) X(on_stWrt) X(on_stXart) X(on_stXrt) X(on_stYart) X(on_stYrt) X(on_stZart) X(on_stZrt) \
    X(on_st_rt) X(on_sta0rt) X(on_sta0t) X(on_sta1rt) X(on_sta1t) X(on_sta2rt) X(on_sta2t) X(on_sta3rt) \
    X(on_sta3t) X(on_sta4rt) X(on_sta4t) X(on_sta5rt) X(on_sta5t) X(on_sta6rt) X(on_sta6t) X(on_sta7rt) \
    X(on_sta7t) X(on_sta8rt) X(on_sta8t) X(on_sta9rt) X(on_sta9t) X(on_staArt) X(on_staAt) X(on_staBrt) \
    X(on_staBt) X(on_staCrt) X(on_staCt) X(on_staDrt) X(on_staDt) X(on_staErt) X(on_staEt) X(on_staFrt) \
    X(on_staFt) X(on_staGrt) X(on_staGt) X(on_staHrt) X(on_staHt) X(on_staIrt) X(on_staIt) X(on_staJrt) \
    X(on_staJt) X(on_staKrt) X(on_staKt) X(on_staLrt) X(on_staLt) X(on_staMrt) X(on_staMt) X(on_staNrt) \
    X(on_staNt) X(on_staOrt) X(on_staOt) X(on_staPrt) X(on_staPt) X(on_staQrt) X(on_staQt) X(on_staRrt) \
    X(on_staSrt) X(on_staSt) X(on_staTrt) X(on_staTt) X(on_staUrt) X(on_staUt) X(on_staVrt) X(on_staVt) \
    X(on_staWrt) X(on_staWt) X(on_staXrt) X(on_staXt) X(on_staYrt) X(on_staYt) X(on_staZrt) X(on_staZt) \
    X(on_sta_t) X(on_staat) X(on_stabrt) X(on_stabt) X(on_stacrt) X(on_stact) X(on_stadrt) X(on_staert) \
    X(on_stafrt) X(on_stagrt) X(on_stahrt) X(on_staht) X(on_stairt) X(on_stait) X(on_stajrt) X(on_stajt) \
    X(on_stakrt) X(on_stakt) X(on_stalrt) X(on_stalt) X(on_stamrt) X(on_stamt) X(on_stanrt) X(on_stant) \
    X(on_staort) X(on_staot) X(on_staprt) X(on_stapt) X(on_staqrt) X(on_staqt) X(on_star0) X(on_star0t) \
    X(on_star1) X(on_star1t) X(on_star2) X(on_star2t) X(on_star3) X(on_star3t) X(on_star4) X(on_star4t) \
    X(on_star5) X(on_star5t) X(on_star6) X(on_star6t) X(on_star7) X(on_star7t) X(on_star8) X(on_star8t) \
    X(on_star9) X(on_star9t) X(on_starA) X(on_starAt) X(on_starB) X(on_starBt) X(on_starC) X(on_starCt) \
    X(on_starD) X(on_starDt) X(on_starE) X(on_starEt) X(on_starF) X(on_starFt) X(on_starG) X(on_starGt) \
    X(on_starH) X(on_starHt) X(on_starI) X(on_starIt) X(on_starJ) X(on_starJt) X(on_starK) X(on_starKt) \
    X(on_starL) X(on_starLt) X(on_starM) X(on_starMt) X(on_starN) X(on_starNt) X(on_starO) X(on_starOt) \
    X(on_starP) X(on_starPt) X(on_starQ) X(on_starQt) X(on_starR) X(on_starRt) X(on_starS) X(on_starSt) \
    X(on_starTt) X(on_starU) X(on_starUt) X(on_starV) X(on_starVt) X(on_starW) X(on_starWt) X(on_starX) \
    X(on_starXt) X(on_starY) X(on_starYt) X(on_starZ) X(on_starZt) X(on_star_) X(on_stara) X(on_starat) \
    X(on_starb) X(on_starbt) X(on_starc) X(on_starct) X(on_stard) X(on_stardt) X(on_stare) X(on_staret) \
    X(on_starft) X(on_stargt) X(on_starht) X(on_stari) X(on_starit) X(on_starj) X(on_starjt) X(on_stark) \
    X(on_starkt) X(on_starl) X(on_starlt) X(on_starm) X(on_starmt) X(on_starn) X(on_starnt) X(on_staro) \
    X(on_starot) X(on_starp) X(on_starpt) X(on_starq) X(on_starqt) X(on_stars) X(on_starst) X(on_start0) \
    X(on_start1) X(on_start2) X(on_start3) X(on_start4) X(on_start5) X(on_start6) X(on_start7) X(on_start8) \
    X(on_start9) X(on_startA) X(on_startB) X(on_startC) X(on_startD) X(on_startE) X(on_startF) X(on_startG) \
    X(on_startH) X(on_startI) X(on_startJ) X(on_startK) X(on_startL) X(on_startM) X(on_startN) X(on_startO) \
    X(on_startP) X(on_startQ) X(on_startR) X(on_startS) X(on_startT) X(on_startU) X(on_startV) X(on_startW) \
    X(on_startX) X(on_startY) X(on_startZ) X(on_start_) X(on_starta) X(on_startb) X(on_startc) X(on_startd) \
    X(on_starte) X(on_startf) X(on_startg) X(on_starth) X(on_starti) X(on_startj) X(on_startk) X(on_startl) \
    X(on_startm) X(on_startn) X(on_starto) X(on_startp) X(on_startq) X(on_startr) X(on_starts) X(on_startu) \
    X(on_startv) X(on_startw) X(on_startx) X(on_starty) X(on_startz) X(on_staru) X(on_starut) X(on_starv) \
    X(on_starvt) X(on_starw) X(on_starwt) X(on_starx) X(on_starxt) X(on_staryt) X(on_starz) X(on_starzt) \
    X(on_stasrt) X(on_stast) X(on_statrt) X(on_staurt) X(on_staut) X(on_stavrt) X(on_stavt) X(on_stawrt) \
    X(on_stawt) X(on_staxrt) X(on_staxt) X(on_stayrt) X(on_stayt) X(on_stazrt) X(on_stazt) X(on_stbart) \
    X(on_stbrt) X(on_stcart) X(on_stcrt) X(on_stdart) X(on_stdrt) X(on_steart) X(on_stert) X(on_stfart) \
    X(on_stfrt) X(on_stgart) X(on_stgrt) X(on_sthart) X(on_sthrt) X(on_stiart) X(on_stirt) X(on_stjart) \
    X(on_stjrt) X(on_stkart) X(on_stkrt) X(on_stlart) X(on_stlrt) X(on_stmart) X(on_stmrt) X(on_stnart) \
    X(on_stnrt) X(on_stoart) X(on_stort) X(on_stpart) X(on_stprt) X(on_stqart) X(on_strart) X(on_strrt) \
    X(on_stsart) X(on_sttrt) X(on_stuart) X(on_sturt) X(on_stvart) X(on_stvrt) X(on_stwart) X(on_stxart) \
    X(on_styart) X(on_styrt) X(on_stzart) X(on_suart) X(on_sutart) X(on_svart) X(on_svtart) X(on_swart) \
    X(on_swtart) X(on_sxart) X(on_sxtart) X(on_sytart) X(on_szart) X(on_sztart) X(on_tstart) X(on_ttart) \
    X(on_ustart) X(on_utart) X(on_vstart) X(on_vtart) X(on_wstart) X(on_xstart) X(on_ystart) X(on_ytart) \
    X(on_zstart) X(ona_start) X(onastart) X(onb_start) X(onbstart) X(onc_start) X(oncstart) X(ond_start) \
    X(ondstart) X(one_start) X(onestart) X(onf_start) X(onfstart) X(ong_start) X(ongstart) X(onh_start) \
    X(onhstart) X(oni_start) X(onistart) X(onj_start) X(onjstart) X(onk_start) X(onkstart) X(onl_start) \
    X(onlstart) X(onm_start) X(onmstart) X(onnstart) X(ono_start) X(onostart) X(onp_start) X(onpstart) \
    X(onq_start) X(onqstart) X(onr_start) X(onrstart) X(ons_start) X(onsstart) X(ont_start) X(ontstart) \
    X(onu_start) X(onustart) X(onv_start) X(onvstart) X(onw_start) X(onwstart) X(onx_start) X(onxstart) \
    X(ony_start) X(onystart) X(onz_start) X(onzstart) X(oo_start) X(op_start) X(opn_start) X(oq_start) \
    X(oqn_start) X(or_start) X(orn_start) X(os_start) X(osn_start) X(ot_start) X(otn_start) X(ou_start) \
    X(oun_start) X(ov_start) X(ovn_start) X(ow_start) X(own_start) X(ox_start) X(oxn_start) X(oy_start) \
    X(oyn_start) X(oz_start) X(ozn_start) X(pon_start) X(qn_start) X(qon_start) X(rn_start) X(ron_start) \
    X(sn_start) X(son_start) X(tn_start) X(ton_start) X(un_start) X(uon_start) X(vn_start) X(von_start) \
    X(wn_start) X(won_start) X(xn_start) X(xon_start) X(yn_start) X(yon_start) X(zn_start) X(zon_start)

// 864 names
#define BORG_DETAIL_NAMES_SIMILAR_TO_ON_STOP_OTHER(X) \
    X(An_stop) X(Aon_stop) X(Bn_stop) X(Bon_stop) X(Cn_stop) X(Con_stop) X(Dn_stop) X(Don_stop) X(En_stop) \
    X(Eon_stop) X(Fn_stop) X(Fon_stop) X(Gn_stop) X(Gon_stop) X(Hn_stop) X(Hon_stop) X(In_stop) X(Ion_stop) \
    X(Jn_stop) X(Jon_stop) X(Kn_stop) X(Kon_stop) X(Ln_stop) X(Lon_stop) X(Mn_stop) X(Mon_stop) X(Nn_stop) \
    X(Non_stop) X(Oon_stop) X(Pn_stop) X(Pon_stop) X(Qn_stop) X(Qon_stop) X(Rn_stop) X(Ron_stop) X(Sn_stop) \
    X(Son_stop) X(Tn_stop) X(Ton_stop) X(Un_stop) X(Uon_stop) X(Vn_stop) X(Von_stop) X(Wn_stop) X(Won_stop) \
    X(Xn_stop) X(Xon_stop) X(Yn_stop) X(Yon_stop) X(Zn_stop) X(Zon_stop) X(_n_stop) X(_on_stop) X(an_stop) \
    X(aon_stop) X(bn_stop) X(bon_stop) X(cn_stop) X(con_stop) X(dn_stop) X(don_stop) X(en_stop) X(eon_stop) \
    X(fn_stop) X(fon_stop) X(gn_stop) X(gon_stop) X(hn_stop) X(hon_stop) X(ion_stop) X(jn_stop) X(jon_stop) \
    X(kon_stop) X(lon_stop) X(mn_stop) X(mon_stop) X(nn_stop) X(non_stop) X(o0_stop) X(o0n_stop) X(o1_stop) \
    X(o1n_stop) X(o2_stop) X(o2n_stop) X(o3_stop) X(o3n_stop) X(o4_stop) X(o4n_stop) X(o5_stop) X(o5n_stop) \
    X(o6_stop) X(o6n_stop) X(o7_stop) X(o7n_stop) X(o8_stop) X(o8n_stop) X(o9_stop) X(o9n_stop) X(oA_stop) \
    X(oAn_stop) X(oB_stop) X(oBn_stop) X(oC_stop) X(oCn_stop) X(oD_stop) X(oDn_stop) X(oE_stop) X(oEn_stop) \
    X(oF_stop) X(oFn_stop) X(oG_stop) X(oGn_stop) X(oH_stop) X(oHn_stop) X(oI_stop) X(oIn_stop) X(oJ_stop) \
    X(oJn_stop) X(oK_stop) X(oKn_stop) X(oL_stop) X(oLn_stop) X(oM_stop) X(oMn_stop) X(oNn_stop) X(oO_stop) \
    X(oOn_stop) X(oP_stop) X(oPn_stop) X(oQ_stop) X(oQn_stop) X(oR_stop) X(oRn_stop) X(oS_stop) X(oSn_stop) \
    X(oT_stop) X(oTn_stop) X(oU_stop) X(oUn_stop) X(oV_stop) X(oVn_stop) X(oW_stop) X(oWn_stop) X(oX_stop) \
    X(oXn_stop) X(oY_stop) X(oYn_stop) X(oZ_stop) X(oZn_stop) X(oa_stop) X(oan_stop) X(obn_stop) X(oc_stop) \
    X(ocn_stop) X(od_stop) X(odn_stop) X(oe_stop) X(oen_stop) X(of_stop) X(ofn_stop) X(ogn_stop) X(ohn_stop) \
    X(oi_stop) X(oin_stop) X(ojn_stop) X(ok_stop) X(okn_stop) X(ol_stop) X(oln_stop) X(omn_stop) X(on0_stop) \
    X(on0stop) X(on1_stop) X(on1stop) X(on2_stop) X(on2stop) X(on3_stop) X(on3stop) X(on4_stop) X(on4stop) \
    X(on5_stop) X(on5stop) X(on6_stop) X(on6stop) X(on7_stop) X(on7stop) X(on8_stop) X(on8stop) X(on9_stop) \
    X(on9stop) X(onA_stop) X(onAstop) X(onB_stop) X(onBstop) X(onC_stop) X(onCstop) X(onD_stop) X(onDstop) \
    X(onE_stop) X(onEstop) X(onF_stop) X(onFstop) X(onG_stop) X(onGstop) X(onH_stop) X(onHstop) X(onI_stop) \
    X(onIstop) X(onJ_stop) X(onJstop) X(onK_stop) X(onKstop) X(onL_stop) X(onLstop) X(onM_stop) X(onMstop) \
    X(onN_stop) X(onNstop) X(onO_stop) X(onOstop) X(onP_stop) X(onPstop) X(onQ_stop) X(onQstop) X(onR_stop) \
    X(onRstop) X(onS_stop) X(onSstop) X(onT_stop) X(onTstop) X(onU_stop) X(onUstop) X(onV_stop) X(onVstop) \
    X(onW_stop) X(onWstop) X(onX_stop) X(onXstop) X(onY_stop) X(onYstop) X(onZ_stop) X(onZstop) X(on_0stop) \
    X(on_0top) X(on_1stop) X(on_1top) X(on_2stop) X(on_2top) X(on_3stop) X(on_3top) X(on_4stop) X(on_4top) \
    X(on_5stop) X(on_5top) X(on_6stop) X(on_6top) X(on_7stop) X(on_7top) X(on_8stop) X(on_8top) X(on_9stop) \
    X(on_9top) X(on_Astop) X(on_Atop) X(on_Bstop) X(on_Btop) X(on_Cstop) X(on_Ctop) X(on_Dstop) X(on_Dtop) \
    X(on_Estop) X(on_Etop) X(on_Fstop) X(on_Ftop) X(on_Gstop) X(on_Gtop) X(on_Hstop) X(on_Htop) X(on_Istop) \
    X(on_Itop) X(on_Jstop) X(on_Jtop) X(on_Kstop) X(on_Ktop) X(on_Lstop) X(on_Ltop) X(on_Mstop) X(on_Mtop) \
    X(on_Nstop) X(on_Ntop) X(on_Ostop) X(on_Otop) X(on_Pstop) X(on_Ptop) X(on_Qstop) X(on_Qtop) X(on_Rstop) \
    X(on_Rtop) X(on_Sstop) X(on_Tstop) X(on_Ttop) X(on_Ustop) X(on_Utop) X(on_Vstop) X(on_Vtop) X(on_Wstop) \
    X(on_Wtop) X(on_Xstop) X(on_Xtop) X(on_Ystop) X(on_Ytop) X(on_Zstop) X(on_Ztop) X(on_astop) X(on_bstop) \
    X(on_btop) X(on_cstop) X(on_dstop) X(on_estop) X(on_fstop) X(on_ftop) X(on_gstop) X(on_gtop) X(on_hstop) \
    X(on_htop) X(on_istop) X(on_itop) X(on_jstop) X(on_jtop) X(on_kstop) X(on_ktop) X(on_lstop) X(on_ltop) \
    X(on_mstop) X(on_mtop) X(on_nstop) X(on_ntop) X(on_ostop) X(on_otop) X(on_pstop) X(on_ptop) X(on_qstop) \
    X(on_rstop) X(on_rtop) X(on_s0op) X(on_s0top) X(on_s1op) X(on_s1top) X(on_s2op) X(on_s2top) X(on_s3op) \
    X(on_s3top) X(on_s4op) X(on_s4top) X(on_s5op) X(on_s5top) X(on_s6op) X(on_s6top) X(on_s7op) X(on_s7top) \
    X(on_s8op) X(on_s8top) X(on_s9op) X(on_s9top) X(on_sAop) X(on_sAtop) X(on_sBop) X(on_sBtop) X(on_sCop) \
    X(on_sCtop) X(on_sDop) X(on_sDtop) X(on_sEop) X(on_sEtop) X(on_sFop) X(on_sFtop) X(on_sGop) X(on_sGtop) \
    X(on_sHop) X(on_sHtop) X(on_sIop) X(on_sItop) X(on_sJop) X(on_sJtop) X(on_sKop) X(on_sKtop) X(on_sLop) \
    X(on_sLtop) X(on_sMop) X(on_sMtop) X(on_sNop) X(on_sNtop) X(on_sOop) X(on_sOtop) X(on_sPop) X(on_sPtop) \
    X(on_sQop) X(on_sQtop) X(on_sRop) X(on_sRtop) X(on_sSop) X(on_sStop) X(on_sTtop) X(on_sUop) X(on_sUtop) \
    X(on_sVop) X(on_sVtop) X(on_sWop) X(on_sWtop) X(on_sXop) X(on_sXtop) X(on_sYop) X(on_sYtop) X(on_sZop) \
    X(on_sZtop) X(on_s_op) X(on_saop) X(on_satop) X(on_sbop) X(on_sbtop) X(on_scop) X(on_sctop) X(on_sdop) \
    X(on_sdtop) X(on_seop) X(on_setop) X(on_sftop) X(on_sgtop) X(on_shtop) X(on_siop) X(on_sitop) X(on_sjop) \
    X(on_sjtop) X(on_skop) X(on_sktop) X(on_slop) X(on_sltop) X(on_smop) X(on_smtop) X(on_snop) X(on_sntop) \
    X(on_soop) X(on_sotop) X(on_spop) X(on_sptop) X(on_sqop) X(on_sqtop) X(on_srtop) X(on_ssop) X(on_st0op) \
    X(on_st0p) X(on_st1op) X(on_st1p) X(on_st2op) X(on_st2p) X(on_st3op) X(on_st3p) X(on_st4op) X(on_st4p) \
    X(on_st5op) X(on_st5p) X(on_st6op) X(on_st6p) X(on_st7op) X(on_st7p) X(on_st8op) X(on_st8p) X(on_st9op) \
    X(on_st9p) X(on_stAop) X(on_stAp) X(on_stBop) X(on_stBp) X(on_stCop) X(on_stCp) X(on_stDop) X(on_stDp) \
    X(on_stEop) X(on_stEp) X(on_stFop) X(on_stFp) X(on_stGop) X(on_stGp) X(on_stHop) X(on_stHp) X(on_stIop) \
    X(on_stIp) X(on_stJop) X(on_stJp) X(on_stKop) X(on_stKp) X(on_stLop) X(on_stLp) X(on_stMop) X(on_stMp) \
    X(on_stNop) X(on_stNp) X(on_stOop) X(on_stPop) X(on_stPp) X(on_stQop) X(on_stQp) X(on_stRop) X(on_stRp) \
    X(on_stSop) X(on_stSp) X(on_stTop) X(on_stTp) X(on_stUop) X(on_stUp) X(on_stVop) X(on_stVp) X(on_stWop) \
    X(on_stWp) X(on_stXop) X(on_stXp) X(on_stYop) X(on_stYp) X(on_stZop) X(on_stZp) X(on_st_p) X(on_staop) \
    X(on_stap) X(on_stbop) X(on_stbp) X(on_stcop) X(on_stcp) X(on_stdop) X(on_stdp) X(on_steop) X(on_step) \
    X(on_stfop) X(on_stfp) X(on_stgop) X(on_stgp) X(on_sthop) X(on_sthp) X(on_stiop) X(on_stjop) X(on_stjp) \
    X(on_stkop) X(on_stlop) X(on_stmop) X(on_stmp) X(on_stnop) X(on_stnp) X(on_sto0) X(on_sto0p) X(on_sto1) \
    X(on_sto1p) X(on_sto2) X(on_sto2p) X(on_sto3) X(on_sto3p) X(on_sto4) X(on_sto4p) X(on_sto5) X(on_sto5p) \
    X(on_sto6) X(on_sto6p) X(on_sto7) X(on_sto7p) X(on_sto8) X(on_sto8p) X(on_sto9) X(on_sto9p) X(on_stoA) \
    X(on_stoAp) X(on_stoB) X(on_stoBp) X(on_stoC) X(on_stoCp) X(on_stoD) X(on_stoDp) X(on_stoE) X(on_stoEp) \
    X(on_stoF) X(on_stoFp) X(on_stoG) X(on_stoGp) X(on_stoH) X(on_stoHp) X(on_stoI) X(on_stoIp) X(on_stoJ) \
    X(on_stoJp) X(on_stoK) X(on_stoKp) X(on_stoL) X(on_stoLp) X(on_stoM) X(on_stoMp) X(on_stoN) X(on_stoNp) \
    X(on_stoO) X(on_stoOp) X(on_stoPp) X(on_stoQ) X(on_stoQp) X(on_stoR) X(on_stoRp) X(on_stoS) X(on_stoSp) \
    X(on_stoT) X(on_stoTp) X(on_stoU) X(on_stoUp) X(on_stoV) X(on_stoVp) X(on_stoW) X(on_stoWp) X(on_stoX) \
    X(on_stoXp) X(on_stoY) X(on_stoYp) X(on_stoZ) X(on_stoZp) X(on_sto_) X(on_stoa) X(on_stoap) X(on_stob) \
    X(on_stobp) X(on_stoc) X(on_stocp) X(on_stod) X(on_stodp) X(on_stoe) X(on_stoep) X(on_stof) X(on_stofp) \
    X(on_stog) X(on_stogp) X(on_stoh) X(on_stohp) X(on_stoi) X(on_stoip) X(on_stoj) X(on_stojp) X(on_stok) \
    X(on_stokp) X(on_stolp) X(on_stom) X(on_stomp) X(on_ston) X(on_stonp) X(on_stop0) X(on_stop1) X(on_stop2) \
    X(on_stop3) X(on_stop4) X(on_stop5) X(on_stop6) X(on_stop7) X(on_stop8) X(on_stop9) X(on_stopA) \
    X(on_stopB) X(on_stopC) X(on_stopD) X(on_stopE) X(on_stopF) X(on_stopG) X(on_stopH) X(on_stopI) \
    X(on_stopJ) X(on_stopK) X(on_stopL) X(on_stopM) X(on_stopN) X(on_stopO) X(on_stopP) X(on_stopQ) \
    X(on_stopR) X(on_stopS) X(on_stopT) X(on_stopU) X(on_stopV) X(on_stopW) X(on_stopX) X(on_stopY) \
    X(on_stopZ) X(on_stop_) X(on_stopa) X(on_stopb) X(on_stopc) X(on_stopd) X(on_stope) X(on_stopf) \
    X(on_stopg) X(on_stoph) X(on_stopi) X(on_stopj) X(on_stopk) X(on_stopl) X(on_stopm) X(on_stopn) \
    X(on_stopo) X(on_stopq) X(on_stopr) X(on_stops) X(on_stopt) X(on_stopu) X(on_stopv) X(on_stopw) \
    X(on_stopx) X(on_stopy) X(on_stopz) X(on_stoq) X(on_stoqp) X(on_stor) X(on_storp) X(on_stos) X(on_stosp) \
    X(on_stot) X(on_stotp) X(on_stou) X(on_stoup) X(on_stov) X(on_stovp) X(on_stow) X(on_stowp) X(on_stox) \
    X(on_stoxp) X(on_stoy) X(on_stoyp) X(on_stoz) X(on_stozp) X(on_stpop) X(on_stqop) X(on_stqp) X(on_strop) \
    X(on_strp) X(on_stsop) X(on_stsp) X(on_sttp) X(on_stuop) X(on_stup) X(on_stvop) X(on_stvp) X(on_stwop) \
    X(on_stwp) X(on_stxop) X(on_stxp) X(on_styop) X(on_styp) X(on_stzop) X(on_stzp) X(on_suop) X(on_sutop) \
    X(on_svop) X(on_svtop) X(on_swop) X(on_swtop) X(on_sxop) X(on_sxtop) X(on_sytop) X(on_szop) X(on_sztop) \
    X(on_tstop) X(on_ttop) X(on_ustop) X(on_utop) X(on_vstop) X(on_vtop) X(on_wstop) X(on_xstop) X(on_ystop) \
    X(on_ytop) X(on_zstop) X(ona_stop) X(onastop) X(onb_stop) X(onbstop) X(onc_stop) X(oncstop) X(ond_stop) \
    X(ondstop) X(one_stop) X(onestop) X(onf_stop) X(onfstop) X(ong_stop) X(ongstop) X(onh_stop) X(onhstop) \
    X(oni_stop) X(onistop) X(onj_stop) X(onjstop) X(onk_stop) X(onkstop) X(onl_stop) X(onlstop) X(onm_stop) \
    X(onmstop) X(onnstop) X(ono_stop) X(onostop) X(onp_stop) X(onpstop) X(onq_stop) X(onqstop) X(onr_stop) \
    X(onrstop) X(ons_stop) X(onsstop) X(ont_stop) X(ontstop) X(onu_stop) X(onustop) X(onv_stop) X(onvstop) \
    X(onw_stop) X(onwstop) X(onx_stop) X(onxstop) X(ony_stop) X(onystop) X(onz_stop) X(onzstop) X(oo_stop) \
    X(op_stop) X(opn_stop) X(oq_stop) X(oqn_stop) X(or_stop) X(orn_stop) X(os_stop) X(osn_stop) X(ot_stop) \
    X(otn_stop) X(ou_stop) X(oun_stop) X(ov_stop) X(ovn_stop) X(ow_stop) X(own_stop) X(ox_stop) X(oxn_stop) \
    X(oy_stop) X(oyn_stop) X(oz_stop) X(ozn_stop) X(pon_stop) X(qn_stop) X(qon_stop) X(rn_stop) X(ron_stop) \
    X(sn_stop) X(son_stop) X(tn_stop) X(ton_stop) X(un_stop) X(uon_stop) X(vn_stop) X(von_stop) X(wn_stop) \
    X(won_stop) X(xn_stop) X(xon_stop) X(yn_stop) X(yon_stop) X(zn_stop) X(zon_stop)
