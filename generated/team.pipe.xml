<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Defence" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="BallInGoal">
 <graphics><position x="11868.0" y="2010.0"/></graphics>
 <name><value>predicate.BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInGoal">
 <graphics><position x="11986.0" y="2010.0"/></graphics>
 <name><value>predicate.NOT_BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="6768.0" y="2010.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInCloseGoal">
 <graphics><position x="6921.0" y="2010.0"/></graphics>
 <name><value>predicate.NOT_BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="8008.0" y="1560.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="8175.0" y="1560.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="8108.0" y="2010.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="8247.0" y="2010.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallMoving2Goal">
 <graphics><position x="7728.0" y="2460.0"/></graphics>
 <name><value>predicate.BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallMoving2Goal">
 <graphics><position x="7881.0" y="2460.0"/></graphics>
 <name><value>predicate.NOT_BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="11988.0" y="3960.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="12113.0" y="3960.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInGoal">
 <graphics><position x="6308.0" y="3960.0"/></graphics>
 <name><value>predicate.Keeper.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInGoal">
 <graphics><position x="6461.0" y="3960.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInCloseGoal">
 <graphics><position x="5184.0" y="3960.0"/></graphics>
 <name><value>predicate.Keeper.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInCloseGoal">
 <graphics><position x="5372.0" y="3960.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInPenaltyArea">
 <graphics><position x="7042.0" y="3960.0"/></graphics>
 <name><value>predicate.Keeper.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInPenaltyArea">
 <graphics><position x="7244.0" y="3960.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInOffGoal">
 <graphics><position x="4788.0" y="3960.0"/></graphics>
 <name><value>predicate.Keeper.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInOffGoal">
 <graphics><position x="4962.0" y="3960.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKClose2Ball">
 <graphics><position x="6652.0" y="3960.0"/></graphics>
 <name><value>predicate.Keeper.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKClose2Ball">
 <graphics><position x="6833.0" y="3960.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKHasBall">
 <graphics><position x="6148.0" y="2460.0"/></graphics>
 <name><value>predicate.Keeper.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKHasBall">
 <graphics><position x="6308.0" y="2460.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInPosition">
 <graphics><position x="6708.0" y="3210.0"/></graphics>
 <name><value>predicate.Keeper.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInPosition">
 <graphics><position x="6889.0" y="3210.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStopped">
 <graphics><position x="4288.0" y="7260.0"/></graphics>
 <name><value>predicate.Keeper.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKStopped">
 <graphics><position x="4448.0" y="7260.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GameStart">
 <graphics><position x="6688.0" y="210.0"/></graphics>
 <name><value>predicate.Keeper.GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GameStart">
 <graphics><position x="68.0" y="8128.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GameStart</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GameOver">
 <graphics><position x="5308.0" y="6210.0"/></graphics>
 <name><value>predicate.Keeper.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GameOver">
 <graphics><position x="5461.0" y="6210.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKSeeBall">
 <graphics><position x="9088.0" y="3960.0"/></graphics>
 <name><value>predicate.Keeper.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKSeeBall">
 <graphics><position x="9248.0" y="3960.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefMarking">
 <graphics><position x="7448.0" y="1560.0"/></graphics>
 <name><value>predicate.Back.DefMarking</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefMarking">
 <graphics><position x="7601.0" y="1560.0"/></graphics>
 <name><value>predicate.NOT_Back.DefMarking</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefOpen">
 <graphics><position x="6548.0" y="1110.0"/></graphics>
 <name><value>predicate.Back.DefOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefOpen">
 <graphics><position x="6680.0" y="1110.0"/></graphics>
 <name><value>predicate.NOT_Back.DefOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefNoBall">
 <graphics><position x="6748.0" y="2460.0"/></graphics>
 <name><value>predicate.Back.DefNoBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefNoBall">
 <graphics><position x="6894.0" y="2460.0"/></graphics>
 <name><value>predicate.NOT_Back.DefNoBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefHasBall">
 <graphics><position x="5808.0" y="2010.0"/></graphics>
 <name><value>predicate.Back.DefHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefHasBall">
 <graphics><position x="5961.0" y="2010.0"/></graphics>
 <name><value>predicate.NOT_Back.DefHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefPassing">
 <graphics><position x="10648.0" y="2010.0"/></graphics>
 <name><value>predicate.Back.DefPassing</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefPassing">
 <graphics><position x="10801.0" y="2010.0"/></graphics>
 <name><value>predicate.NOT_Back.DefPassing</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.CloseTheShotAngle">
 <graphics><position x="26958.0" y="3660.0"/></graphics>
 <name><value>action.Keeper.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.KickBall">
 <graphics><position x="25578.0" y="4110.0"/></graphics>
 <name><value>action.Keeper.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.CatchBall">
 <graphics><position x="26383.0" y="4110.0"/></graphics>
 <name><value>action.Keeper.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.DefendOnGoalLine">
 <graphics><position x="25945.0" y="3660.0"/></graphics>
 <name><value>action.Keeper.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.Go2HomePosition">
 <graphics><position x="26525.0" y="2910.0"/></graphics>
 <name><value>action.Keeper.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.GoTowardsTheBall">
 <graphics><position x="26863.0" y="2610.0"/></graphics>
 <name><value>action.Keeper.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.StopGK">
 <graphics><position x="24058.0" y="6960.0"/></graphics>
 <name><value>action.Keeper.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.GKTask">
 <graphics><position x="19678.0" y="60.0"/></graphics>
 <name><value>task.Keeper.GKTask</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.begin">
 <graphics><position x="25898.0" y="60.0"/></graphics>
 <name><value>Keeper.GKTask.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.plan.done">
 <graphics><position x="19678.0" y="8010.0"/></graphics>
 <name><value>Keeper.plan.done</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.end">
 <graphics><position x="19738.0" y="7710.0"/></graphics>
 <name><value>Keeper.GKTask.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.after.loop">
 <graphics><position x="23978.0" y="6360.0"/></graphics>
 <name><value>Keeper.GKTask.after.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.loop">
 <graphics><position x="24038.0" y="5910.0"/></graphics>
 <name><value>Keeper.GKTask.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.when.NOT_GKHasBall.held">
 <graphics><position x="25418.0" y="510.0"/></graphics>
 <name><value>Keeper.GKTask.when.NOT_GKHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.GKDefend">
 <graphics><position x="22345.0" y="810.0"/></graphics>
 <name><value>task.Keeper.GKDefend</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.begin">
 <graphics><position x="25916.0" y="810.0"/></graphics>
 <name><value>Keeper.GKDefend.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.end">
 <graphics><position x="24438.0" y="5610.0"/></graphics>
 <name><value>Keeper.GKDefend.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.when.GKSeeBall.held">
 <graphics><position x="24738.0" y="1260.0"/></graphics>
 <name><value>Keeper.GKDefend.when.GKSeeBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.BallInterception">
 <graphics><position x="21158.0" y="1710.0"/></graphics>
 <name><value>task.Keeper.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.begin">
 <graphics><position x="25818.0" y="1710.0"/></graphics>
 <name><value>Keeper.BallInterception.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.end">
 <graphics><position x="24438.0" y="5310.0"/></graphics>
 <name><value>Keeper.BallInterception.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.loop">
 <graphics><position x="25238.0" y="5010.0"/></graphics>
 <name><value>Keeper.BallInterception.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.when.BallInPenaltyArea.held">
 <graphics><position x="24758.0" y="2160.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInPenaltyArea.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.LeaveOrStay.T0.taken">
 <graphics><position x="24838.0" y="2610.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T0.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.LeaveGoal">
 <graphics><position x="22778.0" y="2910.0"/></graphics>
 <name><value>task.Keeper.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.begin">
 <graphics><position x="26796.0" y="2910.0"/></graphics>
 <name><value>Keeper.LeaveGoal.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.end">
 <graphics><position x="25398.0" y="4710.0"/></graphics>
 <name><value>Keeper.LeaveGoal.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.loop">
 <graphics><position x="25738.0" y="4410.0"/></graphics>
 <name><value>Keeper.LeaveGoal.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="26624.0" y="3360.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="26203.0" y="3660.0"/></graphics>
 <name><value>Keeper.LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="26263.0" y="3360.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="25074.0" y="3660.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.KickBall.running">
 <graphics><position x="25818.0" y="4110.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="25638.0" y="3660.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.CatchBall.running">
 <graphics><position x="26097.0" y="4110.0"/></graphics>
 <name><value>Keeper.LeaveGoal.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.LeaveOrStay.T1.taken">
 <graphics><position x="25204.0" y="2610.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.DefendOnGoalLine.running">
 <graphics><position x="23218.0" y="2910.0"/></graphics>
 <name><value>Keeper.BallInterception.DefendOnGoalLine.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.LeaveOrStay.Back.taken">
 <graphics><position x="25698.0" y="2610.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.Back.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.after.Go2HomePosition">
 <graphics><position x="25513.0" y="3360.0"/></graphics>
 <name><value>Keeper.BallInterception.after.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.Go2HomePosition.running">
 <graphics><position x="26148.0" y="2910.0"/></graphics>
 <name><value>Keeper.BallInterception.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.DefendOnGoalLine.running_2">
 <graphics><position x="24238.0" y="3660.0"/></graphics>
 <name><value>Keeper.BallInterception.DefendOnGoalLine.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.when.BallInCloseGoal.held">
 <graphics><position x="26315.0" y="2160.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInCloseGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.after.GoTowardsTheBall">
 <graphics><position x="25758.0" y="2910.0"/></graphics>
 <name><value>Keeper.BallInterception.after.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.GoTowardsTheBall.running">
 <graphics><position x="26068.0" y="2610.0"/></graphics>
 <name><value>Keeper.BallInterception.GoTowardsTheBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.CatchBall.running">
 <graphics><position x="25178.0" y="3360.0"/></graphics>
 <name><value>Keeper.BallInterception.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.when.BallInOffGoal.held">
 <graphics><position x="25938.0" y="2160.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInOffGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.after.Go2HomePosition_2">
 <graphics><position x="25876.0" y="3360.0"/></graphics>
 <name><value>Keeper.BallInterception.after.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.Go2HomePosition.running_2">
 <graphics><position x="26472.0" y="2610.0"/></graphics>
 <name><value>Keeper.BallInterception.Go2HomePosition.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.DefendOnGoalLine.running_3">
 <graphics><position x="24636.0" y="3660.0"/></graphics>
 <name><value>Keeper.BallInterception.DefendOnGoalLine.running#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.when.NOT_GKSeeBall.held">
 <graphics><position x="25031.0" y="1260.0"/></graphics>
 <name><value>Keeper.GKDefend.when.NOT_GKSeeBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.Go2HomePosition.running">
 <graphics><position x="23676.0" y="1710.0"/></graphics>
 <name><value>Keeper.GKDefend.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.when.GKHasBall.held">
 <graphics><position x="19958.0" y="510.0"/></graphics>
 <name><value>Keeper.GKTask.when.GKHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.DistributeBall2Teammates">
 <graphics><position x="19878.0" y="810.0"/></graphics>
 <name><value>task.Keeper.DistributeBall2Teammates</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.DistributeBall2Teammates.begin">
 <graphics><position x="22038.0" y="810.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.DistributeBall2Teammates.end">
 <graphics><position x="20018.0" y="4410.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.DistributeBall2Teammates.KickBall.running">
 <graphics><position x="20038.0" y="1260.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.GKStop">
 <graphics><position x="19718.0" y="6660.0"/></graphics>
 <name><value>task.Keeper.GKStop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStop.begin">
 <graphics><position x="24018.0" y="6660.0"/></graphics>
 <name><value>Keeper.GKStop.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStop.end">
 <graphics><position x="19758.0" y="7410.0"/></graphics>
 <name><value>Keeper.GKStop.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStop.StopGK.running">
 <graphics><position x="19758.0" y="6960.0"/></graphics>
 <name><value>Keeper.GKStop.StopGK.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.PassBackToKeeper">
 <graphics><position x="26069.0" y="1710.0"/></graphics>
 <name><value>action.Back.PassBackToKeeper</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.ClearBallUpfield">
 <graphics><position x="27018.0" y="1710.0"/></graphics>
 <name><value>action.Back.ClearBallUpfield</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.LetBallGo">
 <graphics><position x="21998.0" y="2910.0"/></graphics>
 <name><value>action.Back.LetBallGo</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.GetOpen">
 <graphics><position x="26158.0" y="810.0"/></graphics>
 <name><value>action.Back.GetOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.MarkAttacker">
 <graphics><position x="26003.0" y="1260.0"/></graphics>
 <name><value>action.Back.MarkAttacker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.TackleAttacker">
 <graphics><position x="25173.0" y="2160.0"/></graphics>
 <name><value>action.Back.TackleAttacker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.HoldZone">
 <graphics><position x="25718.0" y="810.0"/></graphics>
 <name><value>action.Back.HoldZone</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Back.DefenderTask">
 <graphics><position x="336.0" y="8128.0"/></graphics>
 <name><value>task.Back.DefenderTask</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.begin">
 <graphics><position x="25318.0" y="60.0"/></graphics>
 <name><value>Back.DefenderTask.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.when.DefHasBall.held">
 <graphics><position x="24338.0" y="510.0"/></graphics>
 <name><value>Back.DefenderTask.when.DefHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Back.PlayTheBall">
 <graphics><position x="20178.0" y="810.0"/></graphics>
 <name><value>task.Back.PlayTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.begin">
 <graphics><position x="24718.0" y="810.0"/></graphics>
 <name><value>Back.PlayTheBall.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.end">
 <graphics><position x="21758.0" y="3660.0"/></graphics>
 <name><value>Back.PlayTheBall.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.PassOrClear.PassBack.taken">
 <graphics><position x="25382.0" y="1260.0"/></graphics>
 <name><value>Back.PlayTheBall.PassOrClear.PassBack.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.PassBackToKeeper.running">
 <graphics><position x="24007.0" y="1710.0"/></graphics>
 <name><value>Back.PlayTheBall.PassBackToKeeper.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.PassOrClear.Clear.taken">
 <graphics><position x="26219.0" y="1260.0"/></graphics>
 <name><value>Back.PlayTheBall.PassOrClear.Clear.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.after.ClearBallUpfield">
 <graphics><position x="21638.0" y="2160.0"/></graphics>
 <name><value>Back.PlayTheBall.after.ClearBallUpfield</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.ClearBallUpfield.running">
 <graphics><position x="24638.0" y="1710.0"/></graphics>
 <name><value>Back.PlayTheBall.ClearBallUpfield.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Back.ReleaseBall">
 <graphics><position x="20178.0" y="2610.0"/></graphics>
 <name><value>task.Back.ReleaseBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.ReleaseBall.begin">
 <graphics><position x="21878.0" y="2610.0"/></graphics>
 <name><value>Back.ReleaseBall.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.ReleaseBall.end">
 <graphics><position x="21718.0" y="3360.0"/></graphics>
 <name><value>Back.ReleaseBall.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.ReleaseBall.LetBallGo.running">
 <graphics><position x="21598.0" y="2910.0"/></graphics>
 <name><value>Back.ReleaseBall.LetBallGo.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held">
 <graphics><position x="26418.0" y="510.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.GetOpen.running">
 <graphics><position x="29638.0" y="810.0"/></graphics>
 <name><value>Back.DefenderTask.GetOpen.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held">
 <graphics><position x="24672.0" y="510.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Back.Engage">
 <graphics><position x="22533.0" y="810.0"/></graphics>
 <name><value>task.Back.Engage</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.begin">
 <graphics><position x="24920.0" y="810.0"/></graphics>
 <name><value>Back.Engage.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.end">
 <graphics><position x="22978.0" y="2610.0"/></graphics>
 <name><value>Back.Engage.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.after.MarkAttacker">
 <graphics><position x="23418.0" y="1710.0"/></graphics>
 <name><value>Back.Engage.after.MarkAttacker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.MarkAttacker.running">
 <graphics><position x="25731.0" y="1260.0"/></graphics>
 <name><value>Back.Engage.MarkAttacker.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.TackleAttacker.running">
 <graphics><position x="22818.0" y="2160.0"/></graphics>
 <name><value>Back.Engage.TackleAttacker.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held">
 <graphics><position x="25735.0" y="510.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.HoldZone.running">
 <graphics><position x="25087.0" y="810.0"/></graphics>
 <name><value>Back.DefenderTask.HoldZone.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="BlockedBallLosesSpeed">
 <graphics><position x="12350.0" y="2610.0"/></graphics>
 <name><value>BlockedBallLosesSpeed</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentAttacks">
 <graphics><position x="8309.0" y="2160.0"/></graphics>
 <name><value>OpponentAttacks</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.25</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentShoots">
 <graphics><position x="9662.0" y="2610.0"/></graphics>
 <name><value>OpponentShoots</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallReachesCloseGoal">
 <graphics><position x="11828.0" y="2610.0"/></graphics>
 <name><value>BallReachesCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallEntersGoal">
 <graphics><position x="12204.0" y="2610.0"/></graphics>
 <name><value>BallEntersGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallClearedFromCloseGoal">
 <graphics><position x="7888.0" y="2160.0"/></graphics>
 <name><value>BallClearedFromCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallLeavesPenaltyArea">
 <graphics><position x="8104.0" y="2160.0"/></graphics>
 <name><value>BallLeavesPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentRecoversBall">
 <graphics><position x="12016.0" y="2610.0"/></graphics>
 <name><value>OpponentRecoversBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.35</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CaughtBallStops">
 <graphics><position x="5928.0" y="2610.0"/></graphics>
 <name><value>CaughtBallStops</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal">
 <graphics><position x="7894.0" y="4110.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal">
 <graphics><position x="7101.0" y="4110.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal">
 <graphics><position x="6163.0" y="4110.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal">
 <graphics><position x="5308.0" y="4110.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea">
 <graphics><position x="6620.0" y="4110.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal">
 <graphics><position x="5720.0" y="4110.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKLeavesPosition">
 <graphics><position x="6408.0" y="3360.0"/></graphics>
 <name><value>Keeper.GKLeavesPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.BallMovesAwayFromGK">
 <graphics><position x="9608.0" y="4110.0"/></graphics>
 <name><value>Keeper.BallMovesAwayFromGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKStartsMoving">
 <graphics><position x="88.0" y="2610.0"/></graphics>
 <name><value>Keeper.GKStartsMoving</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>4.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GameEnds">
 <graphics><position x="6688.0" y="360.0"/></graphics>
 <name><value>Keeper.GameEnds</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.000833</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKLosesSightOfBall">
 <graphics><position x="9188.0" y="2610.0"/></graphics>
 <name><value>Keeper.GKLosesSightOfBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.0167</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKSeesBallAgain">
 <graphics><position x="7692.0" y="4110.0"/></graphics>
 <name><value>Keeper.GKSeesBallAgain</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.AttackerShakesOffMarker">
 <graphics><position x="5188.0" y="1710.0"/></graphics>
 <name><value>Back.AttackerShakesOffMarker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.MarkingEndsWithTheAttack">
 <graphics><position x="7568.0" y="1710.0"/></graphics>
 <name><value>Back.MarkingEndsWithTheAttack</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PassCollected">
 <graphics><position x="9488.0" y="2610.0"/></graphics>
 <name><value>Back.PassCollected</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ThrowReachesDefender">
 <graphics><position x="7088.0" y="2610.0"/></graphics>
 <name><value>Back.ThrowReachesDefender</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ChanceToReceiveGone">
 <graphics><position x="9188.0" y="1260.0"/></graphics>
 <name><value>Back.ChanceToReceiveGone</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderDispossessed">
 <graphics><position x="6488.0" y="2160.0"/></graphics>
 <name><value>Back.DefenderDispossessed</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.125</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.CloseTheShotAngle.GKClose2Ball">
 <graphics><position x="17087.0" y="3810.0"/></graphics>
 <name><value>Keeper.CloseTheShotAngle.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.CloseTheShotAngle.BallStopped">
 <graphics><position x="19298.0" y="3810.0"/></graphics>
 <name><value>Keeper.CloseTheShotAngle.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.9</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.KickBall.NOT_GKHasBall">
 <graphics><position x="16485.0" y="4260.0"/></graphics>
 <name><value>Keeper.KickBall.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.CatchBall.GKHasBall">
 <graphics><position x="16736.0" y="4260.0"/></graphics>
 <name><value>Keeper.CatchBall.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal">
 <graphics><position x="16145.0" y="3810.0"/></graphics>
 <name><value>Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea">
 <graphics><position x="16609.0" y="3810.0"/></graphics>
 <name><value>Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal">
 <graphics><position x="15525.0" y="3810.0"/></graphics>
 <name><value>Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.DefendOnGoalLine.BallStopped">
 <graphics><position x="19005.0" y="3810.0"/></graphics>
 <name><value>Keeper.DefendOnGoalLine.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.6</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.Go2HomePosition.GKInPosition">
 <graphics><position x="16425.0" y="3060.0"/></graphics>
 <name><value>Keeper.Go2HomePosition.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GoTowardsTheBall.GKClose2Ball">
 <graphics><position x="16925.0" y="2760.0"/></graphics>
 <name><value>Keeper.GoTowardsTheBall.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.StopGK.GKStopped">
 <graphics><position x="13965.0" y="7110.0"/></graphics>
 <name><value>Keeper.StopGK.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKTask.when.NOT_GKHasBall">
 <graphics><position x="27252.0" y="360.0"/></graphics>
 <name><value>Keeper.GKTask.when.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.call.GKDefend">
 <graphics><position x="25418.0" y="660.0"/></graphics>
 <name><value>Keeper.GKTask.call.GKDefend</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.when.GKSeeBall">
 <graphics><position x="25878.0" y="960.0"/></graphics>
 <name><value>Keeper.GKDefend.when.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.call.BallInterception">
 <graphics><position x="24738.0" y="1410.0"/></graphics>
 <name><value>Keeper.GKDefend.call.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.when.BallInPenaltyArea">
 <graphics><position x="23700.0" y="1860.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.LeaveOrStay.T0">
 <graphics><position x="24838.0" y="2310.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T0</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.call.LeaveGoal">
 <graphics><position x="24838.0" y="2760.0"/></graphics>
 <name><value>Keeper.BallInterception.call.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="27121.0" y="3060.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="26596.0" y="3510.0"/></graphics>
 <name><value>Keeper.LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="25970.0" y="3810.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.when.GKClose2Ball">
 <graphics><position x="26455.0" y="3060.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.KickOrCatch.T1">
 <graphics><position x="26026.0" y="3510.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.start.KickBall">
 <graphics><position x="25365.0" y="3810.0"/></graphics>
 <name><value>Keeper.LeaveGoal.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.KickBall">
 <graphics><position x="25950.0" y="4260.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.KickOrCatch.T2">
 <graphics><position x="26301.0" y="3510.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.start.CatchBall">
 <graphics><position x="25698.0" y="3810.0"/></graphics>
 <name><value>Keeper.LeaveGoal.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.CatchBall">
 <graphics><position x="26487.0" y="4260.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.CatchBall_2">
 <graphics><position x="26208.0" y="4260.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.loop.exit">
 <graphics><position x="25398.0" y="4560.0"/></graphics>
 <name><value>Keeper.LeaveGoal.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.loop.again">
 <graphics><position x="26038.0" y="4560.0"/></graphics>
 <name><value>Keeper.LeaveGoal.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.finish">
 <graphics><position x="25138.0" y="4860.0"/></graphics>
 <name><value>Keeper.LeaveGoal.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.LeaveOrStay.T1">
 <graphics><position x="25162.0" y="2310.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.DefendOnGoalLine">
 <graphics><position x="25162.0" y="2760.0"/></graphics>
 <name><value>Keeper.BallInterception.start.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.DefendOnGoalLine">
 <graphics><position x="24972.0" y="3810.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.LeaveOrStay.Back">
 <graphics><position x="25486.0" y="2310.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.Back</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.Go2HomePosition">
 <graphics><position x="25698.0" y="2760.0"/></graphics>
 <name><value>Keeper.BallInterception.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.Go2HomePosition">
 <graphics><position x="26099.0" y="3060.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.DefendOnGoalLine_2">
 <graphics><position x="25238.0" y="3510.0"/></graphics>
 <name><value>Keeper.BallInterception.start.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.DefendOnGoalLine_2">
 <graphics><position x="24218.0" y="3810.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.when.BallInCloseGoal">
 <graphics><position x="25978.0" y="1860.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.GoTowardsTheBall">
 <graphics><position x="26315.0" y="2310.0"/></graphics>
 <name><value>Keeper.BallInterception.start.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.GoTowardsTheBall">
 <graphics><position x="26198.0" y="2760.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.CatchBall">
 <graphics><position x="25758.0" y="3060.0"/></graphics>
 <name><value>Keeper.BallInterception.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.CatchBall">
 <graphics><position x="25298.0" y="4260.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.CatchBall_2">
 <graphics><position x="25612.0" y="4260.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.when.BallInOffGoal">
 <graphics><position x="26638.0" y="1860.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.Go2HomePosition_2">
 <graphics><position x="25938.0" y="2310.0"/></graphics>
 <name><value>Keeper.BallInterception.start.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.Go2HomePosition_2">
 <graphics><position x="26741.0" y="3060.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.DefendOnGoalLine_3">
 <graphics><position x="25622.0" y="3510.0"/></graphics>
 <name><value>Keeper.BallInterception.start.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.DefendOnGoalLine_3">
 <graphics><position x="24595.0" y="3810.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.loop.exit">
 <graphics><position x="24438.0" y="5160.0"/></graphics>
 <name><value>Keeper.BallInterception.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.loop.again">
 <graphics><position x="25398.0" y="5160.0"/></graphics>
 <name><value>Keeper.BallInterception.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.finish">
 <graphics><position x="24438.0" y="5460.0"/></graphics>
 <name><value>Keeper.BallInterception.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.when.NOT_GKSeeBall">
 <graphics><position x="26146.0" y="960.0"/></graphics>
 <name><value>Keeper.GKDefend.when.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.start.Go2HomePosition">
 <graphics><position x="25045.0" y="1410.0"/></graphics>
 <name><value>Keeper.GKDefend.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.stop.Go2HomePosition">
 <graphics><position x="24818.0" y="3060.0"/></graphics>
 <name><value>Keeper.GKDefend.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.finish">
 <graphics><position x="24438.0" y="5760.0"/></graphics>
 <name><value>Keeper.GKDefend.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.when.GKHasBall">
 <graphics><position x="24597.0" y="360.0"/></graphics>
 <name><value>Keeper.GKTask.when.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.call.DistributeBall2Teammates">
 <graphics><position x="19958.0" y="660.0"/></graphics>
 <name><value>Keeper.GKTask.call.DistributeBall2Teammates</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.DistributeBall2Teammates.start.KickBall">
 <graphics><position x="22038.0" y="960.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.DistributeBall2Teammates.stop.KickBall">
 <graphics><position x="20018.0" y="4260.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.DistributeBall2Teammates.finish">
 <graphics><position x="20038.0" y="4560.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.loop.exit">
 <graphics><position x="24038.0" y="6060.0"/></graphics>
 <name><value>Keeper.GKTask.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.loop.again">
 <graphics><position x="25258.0" y="6060.0"/></graphics>
 <name><value>Keeper.GKTask.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.call.GKStop">
 <graphics><position x="23978.0" y="6510.0"/></graphics>
 <name><value>Keeper.GKTask.call.GKStop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKStop.start.StopGK">
 <graphics><position x="24018.0" y="6810.0"/></graphics>
 <name><value>Keeper.GKStop.start.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKStop.stop.StopGK">
 <graphics><position x="19758.0" y="7110.0"/></graphics>
 <name><value>Keeper.GKStop.stop.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKStop.finish">
 <graphics><position x="19738.0" y="7560.0"/></graphics>
 <name><value>Keeper.GKStop.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.finish">
 <graphics><position x="19678.0" y="7860.0"/></graphics>
 <name><value>Keeper.GKTask.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Back.PassBackToKeeper.DefPassing">
 <graphics><position x="17865.0" y="1860.0"/></graphics>
 <name><value>Back.PassBackToKeeper.DefPassing</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal">
 <graphics><position x="18137.0" y="1860.0"/></graphics>
 <name><value>Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal">
 <graphics><position x="17065.0" y="1860.0"/></graphics>
 <name><value>Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea">
 <graphics><position x="16005.0" y="1860.0"/></graphics>
 <name><value>Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.LetBallGo.DefNoBall">
 <graphics><position x="12625.0" y="3060.0"/></graphics>
 <name><value>Back.LetBallGo.DefNoBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>4.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.GetOpen.DefOpen">
 <graphics><position x="15585.0" y="960.0"/></graphics>
 <name><value>Back.GetOpen.DefOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.MarkAttacker.DefMarking">
 <graphics><position x="15625.0" y="1410.0"/></graphics>
 <name><value>Back.MarkAttacker.DefMarking</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.7</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.TackleAttacker.DefHasBall">
 <graphics><position x="17085.0" y="2310.0"/></graphics>
 <name><value>Back.TackleAttacker.DefHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.HoldZone.DefOpen">
 <graphics><position x="16445.0" y="960.0"/></graphics>
 <name><value>Back.HoldZone.DefOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.when.DefHasBall">
 <graphics><position x="24318.0" y="360.0"/></graphics>
 <name><value>Back.DefenderTask.when.DefHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.call.PlayTheBall">
 <graphics><position x="24338.0" y="660.0"/></graphics>
 <name><value>Back.DefenderTask.call.PlayTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.PassOrClear.PassBack">
 <graphics><position x="24767.0" y="960.0"/></graphics>
 <name><value>Back.PlayTheBall.PassOrClear.PassBack</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.start.PassBackToKeeper">
 <graphics><position x="25633.0" y="1410.0"/></graphics>
 <name><value>Back.PlayTheBall.start.PassBackToKeeper</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.stop.PassBackToKeeper">
 <graphics><position x="24408.0" y="1860.0"/></graphics>
 <name><value>Back.PlayTheBall.stop.PassBackToKeeper</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.PassOrClear.Clear">
 <graphics><position x="25332.0" y="960.0"/></graphics>
 <name><value>Back.PlayTheBall.PassOrClear.Clear</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.start.ClearBallUpfield">
 <graphics><position x="26219.0" y="1410.0"/></graphics>
 <name><value>Back.PlayTheBall.start.ClearBallUpfield</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.stop.ClearBallUpfield">
 <graphics><position x="24998.0" y="1860.0"/></graphics>
 <name><value>Back.PlayTheBall.stop.ClearBallUpfield</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.stop.ClearBallUpfield_2">
 <graphics><position x="24070.0" y="1860.0"/></graphics>
 <name><value>Back.PlayTheBall.stop.ClearBallUpfield#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.call.ReleaseBall">
 <graphics><position x="21638.0" y="2310.0"/></graphics>
 <name><value>Back.PlayTheBall.call.ReleaseBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ReleaseBall.start.LetBallGo">
 <graphics><position x="21878.0" y="2760.0"/></graphics>
 <name><value>Back.ReleaseBall.start.LetBallGo</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ReleaseBall.stop.LetBallGo">
 <graphics><position x="21718.0" y="3060.0"/></graphics>
 <name><value>Back.ReleaseBall.stop.LetBallGo</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ReleaseBall.finish">
 <graphics><position x="21738.0" y="3510.0"/></graphics>
 <name><value>Back.ReleaseBall.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.finish">
 <graphics><position x="21798.0" y="3810.0"/></graphics>
 <name><value>Back.PlayTheBall.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall">
 <graphics><position x="25638.0" y="360.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.start.GetOpen">
 <graphics><position x="26298.0" y="660.0"/></graphics>
 <name><value>Back.DefenderTask.start.GetOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.stop.GetOpen">
 <graphics><position x="29638.0" y="960.0"/></graphics>
 <name><value>Back.DefenderTask.stop.GetOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea">
 <graphics><position x="26064.0" y="360.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.call.Engage">
 <graphics><position x="24644.0" y="660.0"/></graphics>
 <name><value>Back.DefenderTask.call.Engage</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.start.MarkAttacker">
 <graphics><position x="25074.0" y="960.0"/></graphics>
 <name><value>Back.Engage.start.MarkAttacker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.stop.MarkAttacker">
 <graphics><position x="25382.0" y="1410.0"/></graphics>
 <name><value>Back.Engage.stop.MarkAttacker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.stop.MarkAttacker_2">
 <graphics><position x="25954.0" y="1410.0"/></graphics>
 <name><value>Back.Engage.stop.MarkAttacker#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.start.TackleAttacker">
 <graphics><position x="23418.0" y="1860.0"/></graphics>
 <name><value>Back.Engage.start.TackleAttacker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.stop.TackleAttacker">
 <graphics><position x="22798.0" y="2310.0"/></graphics>
 <name><value>Back.Engage.stop.TackleAttacker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.stop.TackleAttacker_2">
 <graphics><position x="23063.0" y="2310.0"/></graphics>
 <name><value>Back.Engage.stop.TackleAttacker#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.finish">
 <graphics><position x="23018.0" y="2760.0"/></graphics>
 <name><value>Back.Engage.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea">
 <graphics><position x="26644.0" y="360.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.start.HoldZone">
 <graphics><position x="25678.0" y="660.0"/></graphics>
 <name><value>Back.DefenderTask.start.HoldZone</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.stop.HoldZone">
 <graphics><position x="28138.0" y="960.0"/></graphics>
 <name><value>Back.DefenderTask.stop.HoldZone</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.stop.HoldZone_2">
 <graphics><position x="22428.0" y="960.0"/></graphics>
 <name><value>Back.DefenderTask.stop.HoldZone#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.stop.HoldZone_3">
 <graphics><position x="24478.0" y="960.0"/></graphics>
 <name><value>Back.DefenderTask.stop.HoldZone#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="BallStopped to BlockedBallLosesSpeed" source="BallStopped" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12003.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="11994.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="11965.0" y="3856.0" curvePoint="false"/>
 <arcpath id="003" x="11965.0" y="3802.0" curvePoint="false"/>
 <arcpath id="004" x="11965.0" y="3706.0" curvePoint="false"/>
 <arcpath id="005" x="11965.0" y="3652.0" curvePoint="false"/>
 <arcpath id="006" x="11965.0" y="3556.0" curvePoint="false"/>
 <arcpath id="007" x="11965.0" y="3502.0" curvePoint="false"/>
 <arcpath id="008" x="11965.0" y="3406.0" curvePoint="false"/>
 <arcpath id="009" x="11965.0" y="3352.0" curvePoint="false"/>
 <arcpath id="010" x="11965.0" y="3256.0" curvePoint="false"/>
 <arcpath id="011" x="11965.0" y="3202.0" curvePoint="false"/>
 <arcpath id="012" x="11965.0" y="3106.0" curvePoint="false"/>
 <arcpath id="013" x="11965.0" y="3052.0" curvePoint="false"/>
 <arcpath id="014" x="11965.0" y="2956.0" curvePoint="false"/>
 <arcpath id="015" x="11965.0" y="2902.0" curvePoint="false"/>
 <arcpath id="016" x="11965.0" y="2806.0" curvePoint="false"/>
 <arcpath id="017" x="11965.0" y="2752.0" curvePoint="false"/>
 <arcpath id="018" x="12365.0" y="2656.0" curvePoint="false"/>
 <arcpath id="019" x="12365.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BlockedBallLosesSpeed" source="BallMoving2Goal" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7743.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="7755.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="12362.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="12365.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to BallStopped" source="BlockedBallLosesSpeed" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12365.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="12365.0" y="2656.0" curvePoint="false"/>
 <arcpath id="002" x="11965.0" y="2752.0" curvePoint="false"/>
 <arcpath id="003" x="11965.0" y="2806.0" curvePoint="false"/>
 <arcpath id="004" x="11965.0" y="2902.0" curvePoint="false"/>
 <arcpath id="005" x="11965.0" y="2956.0" curvePoint="false"/>
 <arcpath id="006" x="11965.0" y="3052.0" curvePoint="false"/>
 <arcpath id="007" x="11965.0" y="3106.0" curvePoint="false"/>
 <arcpath id="008" x="11965.0" y="3202.0" curvePoint="false"/>
 <arcpath id="009" x="11965.0" y="3256.0" curvePoint="false"/>
 <arcpath id="010" x="11965.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="11965.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="11965.0" y="3502.0" curvePoint="false"/>
 <arcpath id="013" x="11965.0" y="3556.0" curvePoint="false"/>
 <arcpath id="014" x="11965.0" y="3652.0" curvePoint="false"/>
 <arcpath id="015" x="11965.0" y="3706.0" curvePoint="false"/>
 <arcpath id="016" x="11965.0" y="3802.0" curvePoint="false"/>
 <arcpath id="017" x="11965.0" y="3856.0" curvePoint="false"/>
 <arcpath id="018" x="11994.0" y="3952.0" curvePoint="false"/>
 <arcpath id="019" x="12003.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="BlockedBallLosesSpeed to NOT_BallMoving2Goal" source="BlockedBallLosesSpeed" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12365.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="12368.0" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="7905.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="7896.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to OpponentAttacks" source="NOT_Keeper.GKHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6317.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="8245.0" y="2356.0" curvePoint="false"/>
 <arcpath id="003" x="8245.0" y="2302.0" curvePoint="false"/>
 <arcpath id="004" x="8324.0" y="2206.0" curvePoint="false"/>
 <arcpath id="005" x="8324.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to OpponentAttacks" source="NOT_Back.DefHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5976.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5982.0" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="8312.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="8324.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to OpponentAttacks" source="NOT_BallInPenaltyArea" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8190.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8198.57142857143" y="1606.0" curvePoint="false"/>
 <arcpath id="002" x="8865.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="8865.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="8865.0" y="1852.0" curvePoint="false"/>
 <arcpath id="005" x="8865.0" y="1906.0" curvePoint="false"/>
 <arcpath id="006" x="8431.0" y="2002.0" curvePoint="false"/>
 <arcpath id="007" x="8431.0" y="2056.0" curvePoint="false"/>
 <arcpath id="008" x="8336.0" y="2152.0" curvePoint="false"/>
 <arcpath id="009" x="8324.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to OpponentAttacks" source="BallInOffGoal" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8123.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="8126.0" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="8318.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="8324.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_Keeper.GKHasBall" source="OpponentAttacks" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8324.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="8324.0" y="2206.0" curvePoint="false"/>
 <arcpath id="002" x="8245.0" y="2302.0" curvePoint="false"/>
 <arcpath id="003" x="8245.0" y="2356.0" curvePoint="false"/>
 <arcpath id="004" x="6317.0" y="2452.0" curvePoint="false"/>
 <arcpath id="005" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_Back.DefHasBall" source="OpponentAttacks" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8324.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="8312.0" y="2152.0" curvePoint="false"/>
 <arcpath id="002" x="5982.0" y="2056.0" curvePoint="false"/>
 <arcpath id="003" x="5976.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to BallInPenaltyArea" source="OpponentAttacks" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8324.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="8330.0" y="2152.0" curvePoint="false"/>
 <arcpath id="002" x="8421.0" y="2056.0" curvePoint="false"/>
 <arcpath id="003" x="8421.0" y="2002.0" curvePoint="false"/>
 <arcpath id="004" x="8825.0" y="1906.0" curvePoint="false"/>
 <arcpath id="005" x="8825.0" y="1852.0" curvePoint="false"/>
 <arcpath id="006" x="8825.0" y="1756.0" curvePoint="false"/>
 <arcpath id="007" x="8825.0" y="1702.0" curvePoint="false"/>
 <arcpath id="008" x="8027.8" y="1606.0" curvePoint="false"/>
 <arcpath id="009" x="8023.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="OpponentAttacks to NOT_BallInOffGoal" source="OpponentAttacks" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8324.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="8324.0" y="2152.0" curvePoint="false"/>
 <arcpath id="002" x="8268.0" y="2056.0" curvePoint="false"/>
 <arcpath id="003" x="8262.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to OpponentShoots" source="BallInPenaltyArea" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8023.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8032.6" y="1606.0" curvePoint="false"/>
 <arcpath id="002" x="11625.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="11625.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="11625.0" y="1852.0" curvePoint="false"/>
 <arcpath id="005" x="11625.0" y="1906.0" curvePoint="false"/>
 <arcpath id="006" x="11625.0" y="2002.0" curvePoint="false"/>
 <arcpath id="007" x="11625.0" y="2056.0" curvePoint="false"/>
 <arcpath id="008" x="11625.0" y="2152.0" curvePoint="false"/>
 <arcpath id="009" x="11625.0" y="2206.0" curvePoint="false"/>
 <arcpath id="010" x="11625.0" y="2302.0" curvePoint="false"/>
 <arcpath id="011" x="11625.0" y="2356.0" curvePoint="false"/>
 <arcpath id="012" x="11625.0" y="2452.0" curvePoint="false"/>
 <arcpath id="013" x="11625.0" y="2506.0" curvePoint="false"/>
 <arcpath id="014" x="9683.0" y="2602.0" curvePoint="false"/>
 <arcpath id="015" x="9677.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to OpponentShoots" source="NOT_BallStopped" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12128.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="12120.8" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="12120.8" y="3864.0" curvePoint="false"/>
 <arcpath id="003" x="9665.0" y="3864.0" curvePoint="false"/>
 <arcpath id="004" x="9665.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="9665.0" y="3802.0" curvePoint="false"/>
 <arcpath id="006" x="9665.0" y="3706.0" curvePoint="false"/>
 <arcpath id="007" x="9665.0" y="3652.0" curvePoint="false"/>
 <arcpath id="008" x="9665.0" y="3556.0" curvePoint="false"/>
 <arcpath id="009" x="9665.0" y="3502.0" curvePoint="false"/>
 <arcpath id="010" x="9665.0" y="3406.0" curvePoint="false"/>
 <arcpath id="011" x="9665.0" y="3352.0" curvePoint="false"/>
 <arcpath id="012" x="9665.0" y="3256.0" curvePoint="false"/>
 <arcpath id="013" x="9665.0" y="3202.0" curvePoint="false"/>
 <arcpath id="014" x="9665.0" y="3106.0" curvePoint="false"/>
 <arcpath id="015" x="9665.0" y="3052.0" curvePoint="false"/>
 <arcpath id="016" x="9665.0" y="2956.0" curvePoint="false"/>
 <arcpath id="017" x="9665.0" y="2902.0" curvePoint="false"/>
 <arcpath id="018" x="9665.0" y="2806.0" curvePoint="false"/>
 <arcpath id="019" x="9665.0" y="2752.0" curvePoint="false"/>
 <arcpath id="020" x="9677.0" y="2656.0" curvePoint="false"/>
 <arcpath id="021" x="9677.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to OpponentShoots" source="NOT_Keeper.GKHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6329.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="9665.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="9677.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to OpponentShoots" source="NOT_Back.DefHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5976.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5988.0" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="11665.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="11665.0" y="2206.0" curvePoint="false"/>
 <arcpath id="004" x="11665.0" y="2302.0" curvePoint="false"/>
 <arcpath id="005" x="11665.0" y="2356.0" curvePoint="false"/>
 <arcpath id="006" x="11665.0" y="2452.0" curvePoint="false"/>
 <arcpath id="007" x="11665.0" y="2506.0" curvePoint="false"/>
 <arcpath id="008" x="9689.0" y="2602.0" curvePoint="false"/>
 <arcpath id="009" x="9677.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to OpponentShoots" source="NOT_BallMoving2Goal" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7896.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="7899.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="9677.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="9677.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallInPenaltyArea" source="OpponentShoots" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9677.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="9683.0" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="11625.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="11625.0" y="2452.0" curvePoint="false"/>
 <arcpath id="004" x="11625.0" y="2356.0" curvePoint="false"/>
 <arcpath id="005" x="11625.0" y="2302.0" curvePoint="false"/>
 <arcpath id="006" x="11625.0" y="2206.0" curvePoint="false"/>
 <arcpath id="007" x="11625.0" y="2152.0" curvePoint="false"/>
 <arcpath id="008" x="11625.0" y="2056.0" curvePoint="false"/>
 <arcpath id="009" x="11625.0" y="2002.0" curvePoint="false"/>
 <arcpath id="010" x="11625.0" y="1906.0" curvePoint="false"/>
 <arcpath id="011" x="11625.0" y="1852.0" curvePoint="false"/>
 <arcpath id="012" x="11625.0" y="1756.0" curvePoint="false"/>
 <arcpath id="013" x="11625.0" y="1702.0" curvePoint="false"/>
 <arcpath id="014" x="8032.6" y="1606.0" curvePoint="false"/>
 <arcpath id="015" x="8023.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_BallStopped" source="OpponentShoots" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9677.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="9677.0" y="2656.0" curvePoint="false"/>
 <arcpath id="002" x="9665.0" y="2752.0" curvePoint="false"/>
 <arcpath id="003" x="9665.0" y="2806.0" curvePoint="false"/>
 <arcpath id="004" x="9665.0" y="2902.0" curvePoint="false"/>
 <arcpath id="005" x="9665.0" y="2956.0" curvePoint="false"/>
 <arcpath id="006" x="9665.0" y="3052.0" curvePoint="false"/>
 <arcpath id="007" x="9665.0" y="3106.0" curvePoint="false"/>
 <arcpath id="008" x="9665.0" y="3202.0" curvePoint="false"/>
 <arcpath id="009" x="9665.0" y="3256.0" curvePoint="false"/>
 <arcpath id="010" x="9665.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="9665.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="9665.0" y="3502.0" curvePoint="false"/>
 <arcpath id="013" x="9665.0" y="3556.0" curvePoint="false"/>
 <arcpath id="014" x="9665.0" y="3652.0" curvePoint="false"/>
 <arcpath id="015" x="9665.0" y="3706.0" curvePoint="false"/>
 <arcpath id="016" x="9665.0" y="3802.0" curvePoint="false"/>
 <arcpath id="017" x="9665.0" y="3856.0" curvePoint="false"/>
 <arcpath id="018" x="9665.0" y="3864.0" curvePoint="false"/>
 <arcpath id="019" x="12120.8" y="3864.0" curvePoint="false"/>
 <arcpath id="020" x="12120.8" y="3952.0" curvePoint="false"/>
 <arcpath id="021" x="12128.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_Keeper.GKHasBall" source="OpponentShoots" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9677.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="9665.0" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="6329.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to NOT_Back.DefHasBall" source="OpponentShoots" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9677.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="9689.0" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="11665.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="11665.0" y="2452.0" curvePoint="false"/>
 <arcpath id="004" x="11665.0" y="2356.0" curvePoint="false"/>
 <arcpath id="005" x="11665.0" y="2302.0" curvePoint="false"/>
 <arcpath id="006" x="11665.0" y="2206.0" curvePoint="false"/>
 <arcpath id="007" x="11665.0" y="2152.0" curvePoint="false"/>
 <arcpath id="008" x="5988.0" y="2056.0" curvePoint="false"/>
 <arcpath id="009" x="5976.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="OpponentShoots to BallMoving2Goal" source="OpponentShoots" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9677.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="9671.0" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="7740.6" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="7743.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallReachesCloseGoal" source="BallMoving2Goal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7743.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="7745.4" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="11835.8" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="11843.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallReachesCloseGoal" source="NOT_BallStopped" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12128.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="12125.6" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="11885.0" y="3856.0" curvePoint="false"/>
 <arcpath id="003" x="11885.0" y="3802.0" curvePoint="false"/>
 <arcpath id="004" x="11885.0" y="3706.0" curvePoint="false"/>
 <arcpath id="005" x="11885.0" y="3652.0" curvePoint="false"/>
 <arcpath id="006" x="11885.0" y="3556.0" curvePoint="false"/>
 <arcpath id="007" x="11885.0" y="3502.0" curvePoint="false"/>
 <arcpath id="008" x="11885.0" y="3406.0" curvePoint="false"/>
 <arcpath id="009" x="11885.0" y="3352.0" curvePoint="false"/>
 <arcpath id="010" x="11885.0" y="3256.0" curvePoint="false"/>
 <arcpath id="011" x="11885.0" y="3202.0" curvePoint="false"/>
 <arcpath id="012" x="11885.0" y="3106.0" curvePoint="false"/>
 <arcpath id="013" x="11885.0" y="3052.0" curvePoint="false"/>
 <arcpath id="014" x="11885.0" y="2956.0" curvePoint="false"/>
 <arcpath id="015" x="11885.0" y="2902.0" curvePoint="false"/>
 <arcpath id="016" x="11885.0" y="2806.0" curvePoint="false"/>
 <arcpath id="017" x="11885.0" y="2752.0" curvePoint="false"/>
 <arcpath id="018" x="11843.0" y="2656.0" curvePoint="false"/>
 <arcpath id="019" x="11843.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to BallReachesCloseGoal" source="NOT_Keeper.GKHasBall" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6331.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="11831.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="11843.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInCloseGoal to BallReachesCloseGoal" source="NOT_BallInCloseGoal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6936.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="6936.0" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="11745.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="11745.0" y="2206.0" curvePoint="false"/>
 <arcpath id="004" x="11745.0" y="2302.0" curvePoint="false"/>
 <arcpath id="005" x="11745.0" y="2356.0" curvePoint="false"/>
 <arcpath id="006" x="11745.0" y="2452.0" curvePoint="false"/>
 <arcpath id="007" x="11745.0" y="2506.0" curvePoint="false"/>
 <arcpath id="008" x="11845.4" y="2602.0" curvePoint="false"/>
 <arcpath id="009" x="11843.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallReachesCloseGoal" source="BallInPenaltyArea" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8023.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8035.0" y="1606.0" curvePoint="false"/>
 <arcpath id="002" x="11705.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="11705.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="11705.0" y="1852.0" curvePoint="false"/>
 <arcpath id="005" x="11705.0" y="1906.0" curvePoint="false"/>
 <arcpath id="006" x="11705.0" y="2002.0" curvePoint="false"/>
 <arcpath id="007" x="11705.0" y="2056.0" curvePoint="false"/>
 <arcpath id="008" x="11705.0" y="2152.0" curvePoint="false"/>
 <arcpath id="009" x="11705.0" y="2206.0" curvePoint="false"/>
 <arcpath id="010" x="11705.0" y="2302.0" curvePoint="false"/>
 <arcpath id="011" x="11705.0" y="2356.0" curvePoint="false"/>
 <arcpath id="012" x="11705.0" y="2452.0" curvePoint="false"/>
 <arcpath id="013" x="11705.0" y="2506.0" curvePoint="false"/>
 <arcpath id="014" x="11840.6" y="2602.0" curvePoint="false"/>
 <arcpath id="015" x="11843.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallMoving2Goal" source="BallReachesCloseGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11843.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="11835.8" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="7745.4" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="7743.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallStopped" source="BallReachesCloseGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11843.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="11843.0" y="2656.0" curvePoint="false"/>
 <arcpath id="002" x="11885.0" y="2752.0" curvePoint="false"/>
 <arcpath id="003" x="11885.0" y="2806.0" curvePoint="false"/>
 <arcpath id="004" x="11885.0" y="2902.0" curvePoint="false"/>
 <arcpath id="005" x="11885.0" y="2956.0" curvePoint="false"/>
 <arcpath id="006" x="11885.0" y="3052.0" curvePoint="false"/>
 <arcpath id="007" x="11885.0" y="3106.0" curvePoint="false"/>
 <arcpath id="008" x="11885.0" y="3202.0" curvePoint="false"/>
 <arcpath id="009" x="11885.0" y="3256.0" curvePoint="false"/>
 <arcpath id="010" x="11885.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="11885.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="11885.0" y="3502.0" curvePoint="false"/>
 <arcpath id="013" x="11885.0" y="3556.0" curvePoint="false"/>
 <arcpath id="014" x="11885.0" y="3652.0" curvePoint="false"/>
 <arcpath id="015" x="11885.0" y="3706.0" curvePoint="false"/>
 <arcpath id="016" x="11885.0" y="3802.0" curvePoint="false"/>
 <arcpath id="017" x="11885.0" y="3856.0" curvePoint="false"/>
 <arcpath id="018" x="12125.6" y="3952.0" curvePoint="false"/>
 <arcpath id="019" x="12128.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_Keeper.GKHasBall" source="BallReachesCloseGoal" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11843.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="11831.0" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="6331.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to BallInCloseGoal" source="BallReachesCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11843.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="11850.2" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="11785.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="11785.0" y="2452.0" curvePoint="false"/>
 <arcpath id="004" x="11785.0" y="2356.0" curvePoint="false"/>
 <arcpath id="005" x="11785.0" y="2302.0" curvePoint="false"/>
 <arcpath id="006" x="11785.0" y="2206.0" curvePoint="false"/>
 <arcpath id="007" x="11785.0" y="2152.0" curvePoint="false"/>
 <arcpath id="008" x="11785.0" y="2060.0" curvePoint="false"/>
 <arcpath id="009" x="6790.2" y="2060.0" curvePoint="false"/>
 <arcpath id="010" x="6790.2" y="2056.0" curvePoint="false"/>
 <arcpath id="011" x="6783.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="BallReachesCloseGoal to NOT_BallInPenaltyArea" source="BallReachesCloseGoal" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11843.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="11855.0" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="11825.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="11825.0" y="2452.0" curvePoint="false"/>
 <arcpath id="004" x="11825.0" y="2356.0" curvePoint="false"/>
 <arcpath id="005" x="11825.0" y="2302.0" curvePoint="false"/>
 <arcpath id="006" x="11825.0" y="2206.0" curvePoint="false"/>
 <arcpath id="007" x="11825.0" y="2152.0" curvePoint="false"/>
 <arcpath id="008" x="11825.0" y="2056.0" curvePoint="false"/>
 <arcpath id="009" x="11825.0" y="2002.0" curvePoint="false"/>
 <arcpath id="010" x="11825.0" y="1906.0" curvePoint="false"/>
 <arcpath id="011" x="11825.0" y="1852.0" curvePoint="false"/>
 <arcpath id="012" x="11825.0" y="1756.0" curvePoint="false"/>
 <arcpath id="013" x="11825.0" y="1702.0" curvePoint="false"/>
 <arcpath id="014" x="8202.0" y="1606.0" curvePoint="false"/>
 <arcpath id="015" x="8190.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to BallEntersGoal" source="BallMoving2Goal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7743.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="7750.2" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="12211.8" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="12219.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to BallEntersGoal" source="NOT_BallStopped" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12128.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="12130.4" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="11925.0" y="3856.0" curvePoint="false"/>
 <arcpath id="003" x="11925.0" y="3802.0" curvePoint="false"/>
 <arcpath id="004" x="11925.0" y="3706.0" curvePoint="false"/>
 <arcpath id="005" x="11925.0" y="3652.0" curvePoint="false"/>
 <arcpath id="006" x="11925.0" y="3556.0" curvePoint="false"/>
 <arcpath id="007" x="11925.0" y="3502.0" curvePoint="false"/>
 <arcpath id="008" x="11925.0" y="3406.0" curvePoint="false"/>
 <arcpath id="009" x="11925.0" y="3352.0" curvePoint="false"/>
 <arcpath id="010" x="11925.0" y="3256.0" curvePoint="false"/>
 <arcpath id="011" x="11925.0" y="3202.0" curvePoint="false"/>
 <arcpath id="012" x="11925.0" y="3106.0" curvePoint="false"/>
 <arcpath id="013" x="11925.0" y="3052.0" curvePoint="false"/>
 <arcpath id="014" x="11925.0" y="2956.0" curvePoint="false"/>
 <arcpath id="015" x="11925.0" y="2902.0" curvePoint="false"/>
 <arcpath id="016" x="11925.0" y="2806.0" curvePoint="false"/>
 <arcpath id="017" x="11925.0" y="2752.0" curvePoint="false"/>
 <arcpath id="018" x="12219.0" y="2656.0" curvePoint="false"/>
 <arcpath id="019" x="12219.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to BallEntersGoal" source="NOT_Keeper.GKHasBall" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6335.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="12207.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="12219.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInGoal to BallEntersGoal" source="NOT_BallInGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12001.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="12001.0" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="11985.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="11985.0" y="2206.0" curvePoint="false"/>
 <arcpath id="004" x="11985.0" y="2302.0" curvePoint="false"/>
 <arcpath id="005" x="11985.0" y="2356.0" curvePoint="false"/>
 <arcpath id="006" x="11985.0" y="2452.0" curvePoint="false"/>
 <arcpath id="007" x="11985.0" y="2506.0" curvePoint="false"/>
 <arcpath id="008" x="12231.0" y="2602.0" curvePoint="false"/>
 <arcpath id="009" x="12219.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallEntersGoal" source="BallInCloseGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6783.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="6795.0" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="6795.0" y="2064.0" curvePoint="false"/>
 <arcpath id="003" x="11865.0" y="2064.0" curvePoint="false"/>
 <arcpath id="004" x="11865.0" y="2152.0" curvePoint="false"/>
 <arcpath id="005" x="11865.0" y="2206.0" curvePoint="false"/>
 <arcpath id="006" x="11865.0" y="2302.0" curvePoint="false"/>
 <arcpath id="007" x="11865.0" y="2356.0" curvePoint="false"/>
 <arcpath id="008" x="11865.0" y="2452.0" curvePoint="false"/>
 <arcpath id="009" x="11865.0" y="2506.0" curvePoint="false"/>
 <arcpath id="010" x="12216.6" y="2602.0" curvePoint="false"/>
 <arcpath id="011" x="12219.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallMoving2Goal" source="BallEntersGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12219.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="12211.8" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="7750.2" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="7743.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallStopped" source="BallEntersGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12219.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="12219.0" y="2656.0" curvePoint="false"/>
 <arcpath id="002" x="11925.0" y="2752.0" curvePoint="false"/>
 <arcpath id="003" x="11925.0" y="2806.0" curvePoint="false"/>
 <arcpath id="004" x="11925.0" y="2902.0" curvePoint="false"/>
 <arcpath id="005" x="11925.0" y="2956.0" curvePoint="false"/>
 <arcpath id="006" x="11925.0" y="3052.0" curvePoint="false"/>
 <arcpath id="007" x="11925.0" y="3106.0" curvePoint="false"/>
 <arcpath id="008" x="11925.0" y="3202.0" curvePoint="false"/>
 <arcpath id="009" x="11925.0" y="3256.0" curvePoint="false"/>
 <arcpath id="010" x="11925.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="11925.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="11925.0" y="3502.0" curvePoint="false"/>
 <arcpath id="013" x="11925.0" y="3556.0" curvePoint="false"/>
 <arcpath id="014" x="11925.0" y="3652.0" curvePoint="false"/>
 <arcpath id="015" x="11925.0" y="3706.0" curvePoint="false"/>
 <arcpath id="016" x="11925.0" y="3802.0" curvePoint="false"/>
 <arcpath id="017" x="11925.0" y="3856.0" curvePoint="false"/>
 <arcpath id="018" x="12130.4" y="3952.0" curvePoint="false"/>
 <arcpath id="019" x="12128.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_Keeper.GKHasBall" source="BallEntersGoal" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12219.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="12207.0" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="6335.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to BallInGoal" source="BallEntersGoal" target="BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12219.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="12226.2" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="11945.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="11945.0" y="2452.0" curvePoint="false"/>
 <arcpath id="004" x="11945.0" y="2356.0" curvePoint="false"/>
 <arcpath id="005" x="11945.0" y="2302.0" curvePoint="false"/>
 <arcpath id="006" x="11945.0" y="2206.0" curvePoint="false"/>
 <arcpath id="007" x="11945.0" y="2152.0" curvePoint="false"/>
 <arcpath id="008" x="11883.0" y="2056.0" curvePoint="false"/>
 <arcpath id="009" x="11883.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="BallEntersGoal to NOT_BallInCloseGoal" source="BallEntersGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12219.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="12221.4" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="11905.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="11905.0" y="2452.0" curvePoint="false"/>
 <arcpath id="004" x="11905.0" y="2356.0" curvePoint="false"/>
 <arcpath id="005" x="11905.0" y="2302.0" curvePoint="false"/>
 <arcpath id="006" x="11905.0" y="2206.0" curvePoint="false"/>
 <arcpath id="007" x="11905.0" y="2152.0" curvePoint="false"/>
 <arcpath id="008" x="6942.0" y="2056.0" curvePoint="false"/>
 <arcpath id="009" x="6936.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallClearedFromCloseGoal" source="NOT_BallMoving2Goal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7896.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="7890.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="7885.0" y="2356.0" curvePoint="false"/>
 <arcpath id="003" x="7885.0" y="2302.0" curvePoint="false"/>
 <arcpath id="004" x="7900.0" y="2206.0" curvePoint="false"/>
 <arcpath id="005" x="7903.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to BallClearedFromCloseGoal" source="NOT_Keeper.GKHasBall" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6311.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="8125.0" y="2356.0" curvePoint="false"/>
 <arcpath id="003" x="8125.0" y="2302.0" curvePoint="false"/>
 <arcpath id="004" x="7906.0" y="2206.0" curvePoint="false"/>
 <arcpath id="005" x="7903.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to BallClearedFromCloseGoal" source="NOT_BallInPenaltyArea" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8190.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8191.714285714285" y="1606.0" curvePoint="false"/>
 <arcpath id="002" x="8565.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="8565.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="8125.0" y="1852.0" curvePoint="false"/>
 <arcpath id="005" x="8125.0" y="1906.0" curvePoint="false"/>
 <arcpath id="006" x="7885.0" y="2002.0" curvePoint="false"/>
 <arcpath id="007" x="7885.0" y="2056.0" curvePoint="false"/>
 <arcpath id="008" x="7912.0" y="2152.0" curvePoint="false"/>
 <arcpath id="009" x="7903.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to BallClearedFromCloseGoal" source="BallInCloseGoal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6783.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="6785.4" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="7894.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="7903.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallMoving2Goal" source="BallClearedFromCloseGoal" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7903.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="7900.0" y="2206.0" curvePoint="false"/>
 <arcpath id="002" x="7885.0" y="2302.0" curvePoint="false"/>
 <arcpath id="003" x="7885.0" y="2356.0" curvePoint="false"/>
 <arcpath id="004" x="7890.0" y="2452.0" curvePoint="false"/>
 <arcpath id="005" x="7896.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_Keeper.GKHasBall" source="BallClearedFromCloseGoal" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7903.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="7906.0" y="2206.0" curvePoint="false"/>
 <arcpath id="002" x="8125.0" y="2302.0" curvePoint="false"/>
 <arcpath id="003" x="8125.0" y="2356.0" curvePoint="false"/>
 <arcpath id="004" x="6311.0" y="2452.0" curvePoint="false"/>
 <arcpath id="005" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to BallInPenaltyArea" source="BallClearedFromCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7903.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="7906.0" y="2152.0" curvePoint="false"/>
 <arcpath id="002" x="7845.0" y="2056.0" curvePoint="false"/>
 <arcpath id="003" x="7845.0" y="2002.0" curvePoint="false"/>
 <arcpath id="004" x="8085.0" y="1906.0" curvePoint="false"/>
 <arcpath id="005" x="8085.0" y="1852.0" curvePoint="false"/>
 <arcpath id="006" x="8525.0" y="1756.0" curvePoint="false"/>
 <arcpath id="007" x="8525.0" y="1702.0" curvePoint="false"/>
 <arcpath id="008" x="8023.0" y="1606.0" curvePoint="false"/>
 <arcpath id="009" x="8023.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="BallClearedFromCloseGoal to NOT_BallInCloseGoal" source="BallClearedFromCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7903.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="7900.0" y="2152.0" curvePoint="false"/>
 <arcpath id="002" x="6930.0" y="2056.0" curvePoint="false"/>
 <arcpath id="003" x="6936.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to BallLeavesPenaltyArea" source="NOT_BallMoving2Goal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7896.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="7896.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="8045.0" y="2356.0" curvePoint="false"/>
 <arcpath id="003" x="8045.0" y="2302.0" curvePoint="false"/>
 <arcpath id="004" x="8116.0" y="2206.0" curvePoint="false"/>
 <arcpath id="005" x="8119.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to BallLeavesPenaltyArea" source="NOT_Keeper.GKHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6320.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="8285.0" y="2356.0" curvePoint="false"/>
 <arcpath id="003" x="8285.0" y="2302.0" curvePoint="false"/>
 <arcpath id="004" x="8122.0" y="2206.0" curvePoint="false"/>
 <arcpath id="005" x="8119.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to BallLeavesPenaltyArea" source="NOT_Back.DefHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5976.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5979.0" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="8107.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="8119.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to BallLeavesPenaltyArea" source="NOT_BallInOffGoal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8262.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="8262.0" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="8131.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="8119.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to BallLeavesPenaltyArea" source="BallInPenaltyArea" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8023.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8025.4" y="1606.0" curvePoint="false"/>
 <arcpath id="002" x="8665.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="8665.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="8305.0" y="1852.0" curvePoint="false"/>
 <arcpath id="005" x="8305.0" y="1906.0" curvePoint="false"/>
 <arcpath id="006" x="7985.0" y="2002.0" curvePoint="false"/>
 <arcpath id="007" x="7985.0" y="2056.0" curvePoint="false"/>
 <arcpath id="008" x="8113.0" y="2152.0" curvePoint="false"/>
 <arcpath id="009" x="8119.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallMoving2Goal" source="BallLeavesPenaltyArea" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8119.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="8116.0" y="2206.0" curvePoint="false"/>
 <arcpath id="002" x="8045.0" y="2302.0" curvePoint="false"/>
 <arcpath id="003" x="8045.0" y="2356.0" curvePoint="false"/>
 <arcpath id="004" x="7896.0" y="2452.0" curvePoint="false"/>
 <arcpath id="005" x="7896.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_Keeper.GKHasBall" source="BallLeavesPenaltyArea" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8119.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="8122.0" y="2206.0" curvePoint="false"/>
 <arcpath id="002" x="8285.0" y="2302.0" curvePoint="false"/>
 <arcpath id="003" x="8285.0" y="2356.0" curvePoint="false"/>
 <arcpath id="004" x="6320.0" y="2452.0" curvePoint="false"/>
 <arcpath id="005" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_Back.DefHasBall" source="BallLeavesPenaltyArea" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8119.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="8107.0" y="2152.0" curvePoint="false"/>
 <arcpath id="002" x="5979.0" y="2056.0" curvePoint="false"/>
 <arcpath id="003" x="5976.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to BallInOffGoal" source="BallLeavesPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8119.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="8125.0" y="2152.0" curvePoint="false"/>
 <arcpath id="002" x="8120.0" y="2056.0" curvePoint="false"/>
 <arcpath id="003" x="8123.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="BallLeavesPenaltyArea to NOT_BallInPenaltyArea" source="BallLeavesPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8119.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="8119.0" y="2152.0" curvePoint="false"/>
 <arcpath id="002" x="8065.0" y="2056.0" curvePoint="false"/>
 <arcpath id="003" x="8065.0" y="2002.0" curvePoint="false"/>
 <arcpath id="004" x="8725.0" y="1906.0" curvePoint="false"/>
 <arcpath id="005" x="8725.0" y="1852.0" curvePoint="false"/>
 <arcpath id="006" x="8725.0" y="1756.0" curvePoint="false"/>
 <arcpath id="007" x="8725.0" y="1702.0" curvePoint="false"/>
 <arcpath id="008" x="8195.142857142857" y="1606.0" curvePoint="false"/>
 <arcpath id="009" x="8190.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to OpponentRecoversBall" source="NOT_Keeper.GKHasBall" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6333.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="12031.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="12031.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="BallStopped to OpponentRecoversBall" source="BallStopped" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12003.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="12000.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="12005.0" y="3856.0" curvePoint="false"/>
 <arcpath id="003" x="12005.0" y="3802.0" curvePoint="false"/>
 <arcpath id="004" x="12005.0" y="3706.0" curvePoint="false"/>
 <arcpath id="005" x="12005.0" y="3652.0" curvePoint="false"/>
 <arcpath id="006" x="12005.0" y="3556.0" curvePoint="false"/>
 <arcpath id="007" x="12005.0" y="3502.0" curvePoint="false"/>
 <arcpath id="008" x="12005.0" y="3406.0" curvePoint="false"/>
 <arcpath id="009" x="12005.0" y="3352.0" curvePoint="false"/>
 <arcpath id="010" x="12005.0" y="3256.0" curvePoint="false"/>
 <arcpath id="011" x="12005.0" y="3202.0" curvePoint="false"/>
 <arcpath id="012" x="12005.0" y="3106.0" curvePoint="false"/>
 <arcpath id="013" x="12005.0" y="3052.0" curvePoint="false"/>
 <arcpath id="014" x="12005.0" y="2956.0" curvePoint="false"/>
 <arcpath id="015" x="12005.0" y="2902.0" curvePoint="false"/>
 <arcpath id="016" x="12005.0" y="2806.0" curvePoint="false"/>
 <arcpath id="017" x="12005.0" y="2752.0" curvePoint="false"/>
 <arcpath id="018" x="12034.0" y="2656.0" curvePoint="false"/>
 <arcpath id="019" x="12031.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_Keeper.GKHasBall" source="OpponentRecoversBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12031.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="12031.0" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="6333.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="OpponentRecoversBall to NOT_BallStopped" source="OpponentRecoversBall" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12031.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="12028.0" y="2656.0" curvePoint="false"/>
 <arcpath id="002" x="9625.0" y="2752.0" curvePoint="false"/>
 <arcpath id="003" x="9625.0" y="2806.0" curvePoint="false"/>
 <arcpath id="004" x="9625.0" y="2902.0" curvePoint="false"/>
 <arcpath id="005" x="9625.0" y="2956.0" curvePoint="false"/>
 <arcpath id="006" x="9625.0" y="3052.0" curvePoint="false"/>
 <arcpath id="007" x="9625.0" y="3106.0" curvePoint="false"/>
 <arcpath id="008" x="9625.0" y="3202.0" curvePoint="false"/>
 <arcpath id="009" x="9625.0" y="3256.0" curvePoint="false"/>
 <arcpath id="010" x="9625.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="9625.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="9625.0" y="3502.0" curvePoint="false"/>
 <arcpath id="013" x="9625.0" y="3556.0" curvePoint="false"/>
 <arcpath id="014" x="9625.0" y="3652.0" curvePoint="false"/>
 <arcpath id="015" x="9625.0" y="3706.0" curvePoint="false"/>
 <arcpath id="016" x="9625.0" y="3802.0" curvePoint="false"/>
 <arcpath id="017" x="9625.0" y="3856.0" curvePoint="false"/>
 <arcpath id="018" x="9625.0" y="3860.0" curvePoint="false"/>
 <arcpath id="019" x="12116.0" y="3860.0" curvePoint="false"/>
 <arcpath id="020" x="12116.0" y="3952.0" curvePoint="false"/>
 <arcpath id="021" x="12128.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to CaughtBallStops" source="Keeper.GKHasBall" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6163.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6161.285714285715" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="5937.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="5943.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to CaughtBallStops" source="BallMoving2Goal" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7743.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="7735.8" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="5943.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="5943.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to Keeper.GKHasBall" source="CaughtBallStops" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5943.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="5937.0" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="6161.285714285715" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="6163.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="CaughtBallStops to NOT_BallMoving2Goal" source="CaughtBallStops" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5943.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="5949.0" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="7887.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="7896.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6667.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6675.571428571428" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="7906.6" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="7909.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="BallInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8023.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8030.2" y="1606.0" curvePoint="false"/>
 <arcpath id="002" x="11505.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="11505.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="11505.0" y="1852.0" curvePoint="false"/>
 <arcpath id="005" x="11505.0" y="1906.0" curvePoint="false"/>
 <arcpath id="006" x="10225.0" y="2002.0" curvePoint="false"/>
 <arcpath id="007" x="10225.0" y="2056.0" curvePoint="false"/>
 <arcpath id="008" x="10225.0" y="2152.0" curvePoint="false"/>
 <arcpath id="009" x="10225.0" y="2206.0" curvePoint="false"/>
 <arcpath id="010" x="10225.0" y="2302.0" curvePoint="false"/>
 <arcpath id="011" x="10225.0" y="2356.0" curvePoint="false"/>
 <arcpath id="012" x="10225.0" y="2452.0" curvePoint="false"/>
 <arcpath id="013" x="10225.0" y="2506.0" curvePoint="false"/>
 <arcpath id="014" x="9408.0" y="2602.0" curvePoint="false"/>
 <arcpath id="015" x="9408.0" y="2656.0" curvePoint="false"/>
 <arcpath id="016" x="9305.0" y="2752.0" curvePoint="false"/>
 <arcpath id="017" x="9305.0" y="2806.0" curvePoint="false"/>
 <arcpath id="018" x="9305.0" y="2902.0" curvePoint="false"/>
 <arcpath id="019" x="9305.0" y="2956.0" curvePoint="false"/>
 <arcpath id="020" x="9305.0" y="3052.0" curvePoint="false"/>
 <arcpath id="021" x="9305.0" y="3106.0" curvePoint="false"/>
 <arcpath id="022" x="9305.0" y="3202.0" curvePoint="false"/>
 <arcpath id="023" x="9305.0" y="3256.0" curvePoint="false"/>
 <arcpath id="024" x="9305.0" y="3352.0" curvePoint="false"/>
 <arcpath id="025" x="9305.0" y="3406.0" curvePoint="false"/>
 <arcpath id="026" x="9305.0" y="3502.0" curvePoint="false"/>
 <arcpath id="027" x="9305.0" y="3556.0" curvePoint="false"/>
 <arcpath id="028" x="9305.0" y="3652.0" curvePoint="false"/>
 <arcpath id="029" x="9305.0" y="3706.0" curvePoint="false"/>
 <arcpath id="030" x="9305.0" y="3802.0" curvePoint="false"/>
 <arcpath id="031" x="9305.0" y="3856.0" curvePoint="false"/>
 <arcpath id="032" x="9443.0" y="3952.0" curvePoint="false"/>
 <arcpath id="033" x="9443.0" y="4006.0" curvePoint="false"/>
 <arcpath id="034" x="7921.0" y="4102.0" curvePoint="false"/>
 <arcpath id="035" x="7909.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="NOT_Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7259.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="7268.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="7916.2" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="7909.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInGoal to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="Keeper.GKInGoal" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6326.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="7897.0" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="7909.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7909.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="7906.6" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="6675.571428571428" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="6667.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to BallInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7909.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="7921.0" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="9443.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="9443.0" y="3952.0" curvePoint="false"/>
 <arcpath id="004" x="9305.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="9305.0" y="3802.0" curvePoint="false"/>
 <arcpath id="006" x="9305.0" y="3706.0" curvePoint="false"/>
 <arcpath id="007" x="9305.0" y="3652.0" curvePoint="false"/>
 <arcpath id="008" x="9305.0" y="3556.0" curvePoint="false"/>
 <arcpath id="009" x="9305.0" y="3502.0" curvePoint="false"/>
 <arcpath id="010" x="9305.0" y="3406.0" curvePoint="false"/>
 <arcpath id="011" x="9305.0" y="3352.0" curvePoint="false"/>
 <arcpath id="012" x="9305.0" y="3256.0" curvePoint="false"/>
 <arcpath id="013" x="9305.0" y="3202.0" curvePoint="false"/>
 <arcpath id="014" x="9305.0" y="3106.0" curvePoint="false"/>
 <arcpath id="015" x="9305.0" y="3052.0" curvePoint="false"/>
 <arcpath id="016" x="9305.0" y="2956.0" curvePoint="false"/>
 <arcpath id="017" x="9305.0" y="2902.0" curvePoint="false"/>
 <arcpath id="018" x="9305.0" y="2806.0" curvePoint="false"/>
 <arcpath id="019" x="9305.0" y="2752.0" curvePoint="false"/>
 <arcpath id="020" x="9408.0" y="2656.0" curvePoint="false"/>
 <arcpath id="021" x="9408.0" y="2602.0" curvePoint="false"/>
 <arcpath id="022" x="10225.0" y="2506.0" curvePoint="false"/>
 <arcpath id="023" x="10225.0" y="2452.0" curvePoint="false"/>
 <arcpath id="024" x="10225.0" y="2356.0" curvePoint="false"/>
 <arcpath id="025" x="10225.0" y="2302.0" curvePoint="false"/>
 <arcpath id="026" x="10225.0" y="2206.0" curvePoint="false"/>
 <arcpath id="027" x="10225.0" y="2152.0" curvePoint="false"/>
 <arcpath id="028" x="10225.0" y="2056.0" curvePoint="false"/>
 <arcpath id="029" x="10225.0" y="2002.0" curvePoint="false"/>
 <arcpath id="030" x="11505.0" y="1906.0" curvePoint="false"/>
 <arcpath id="031" x="11505.0" y="1852.0" curvePoint="false"/>
 <arcpath id="032" x="11505.0" y="1756.0" curvePoint="false"/>
 <arcpath id="033" x="11505.0" y="1702.0" curvePoint="false"/>
 <arcpath id="034" x="8030.2" y="1606.0" curvePoint="false"/>
 <arcpath id="035" x="8023.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7909.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="7911.4" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="7066.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="7057.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to NOT_Keeper.GKInGoal" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="NOT_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7909.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="7901.8" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="6479.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="6476.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6667.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6668.714285714285" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="7118.4" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="7116.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="BallInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8023.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8015.8" y="1606.0" curvePoint="false"/>
 <arcpath id="002" x="5429.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="5429.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="6145.0" y="1852.0" curvePoint="false"/>
 <arcpath id="005" x="6145.0" y="1906.0" curvePoint="false"/>
 <arcpath id="006" x="6605.0" y="2002.0" curvePoint="false"/>
 <arcpath id="007" x="6605.0" y="2056.0" curvePoint="false"/>
 <arcpath id="008" x="6718.0" y="2152.0" curvePoint="false"/>
 <arcpath id="009" x="6718.0" y="2206.0" curvePoint="false"/>
 <arcpath id="010" x="6665.0" y="2302.0" curvePoint="false"/>
 <arcpath id="011" x="6665.0" y="2356.0" curvePoint="false"/>
 <arcpath id="012" x="7065.0" y="2452.0" curvePoint="false"/>
 <arcpath id="013" x="7065.0" y="2506.0" curvePoint="false"/>
 <arcpath id="014" x="6525.0" y="2602.0" curvePoint="false"/>
 <arcpath id="015" x="6525.0" y="2656.0" curvePoint="false"/>
 <arcpath id="016" x="6705.0" y="2752.0" curvePoint="false"/>
 <arcpath id="017" x="6705.0" y="2806.0" curvePoint="false"/>
 <arcpath id="018" x="6345.0" y="2902.0" curvePoint="false"/>
 <arcpath id="019" x="6345.0" y="2956.0" curvePoint="false"/>
 <arcpath id="020" x="6345.0" y="3052.0" curvePoint="false"/>
 <arcpath id="021" x="6345.0" y="3106.0" curvePoint="false"/>
 <arcpath id="022" x="6305.0" y="3202.0" curvePoint="false"/>
 <arcpath id="023" x="6305.0" y="3256.0" curvePoint="false"/>
 <arcpath id="024" x="6614.0" y="3352.0" curvePoint="false"/>
 <arcpath id="025" x="6614.0" y="3406.0" curvePoint="false"/>
 <arcpath id="026" x="6445.0" y="3502.0" curvePoint="false"/>
 <arcpath id="027" x="6445.0" y="3556.0" curvePoint="false"/>
 <arcpath id="028" x="6685.0" y="3652.0" curvePoint="false"/>
 <arcpath id="029" x="6685.0" y="3706.0" curvePoint="false"/>
 <arcpath id="030" x="6685.0" y="3802.0" curvePoint="false"/>
 <arcpath id="031" x="6685.0" y="3856.0" curvePoint="false"/>
 <arcpath id="032" x="6639.0" y="3952.0" curvePoint="false"/>
 <arcpath id="033" x="6639.0" y="4006.0" curvePoint="false"/>
 <arcpath id="034" x="7113.6" y="4102.0" curvePoint="false"/>
 <arcpath id="035" x="7116.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="NOT_Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7259.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="7262.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="7128.0" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="7116.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInCloseGoal to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5199.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="5208.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="7104.0" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="7116.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7116.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="7118.4" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="6668.714285714285" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="6667.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to BallInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7116.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="7113.6" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="6639.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="6639.0" y="3952.0" curvePoint="false"/>
 <arcpath id="004" x="6685.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="6685.0" y="3802.0" curvePoint="false"/>
 <arcpath id="006" x="6685.0" y="3706.0" curvePoint="false"/>
 <arcpath id="007" x="6685.0" y="3652.0" curvePoint="false"/>
 <arcpath id="008" x="6445.0" y="3556.0" curvePoint="false"/>
 <arcpath id="009" x="6445.0" y="3502.0" curvePoint="false"/>
 <arcpath id="010" x="6614.0" y="3406.0" curvePoint="false"/>
 <arcpath id="011" x="6614.0" y="3352.0" curvePoint="false"/>
 <arcpath id="012" x="6305.0" y="3256.0" curvePoint="false"/>
 <arcpath id="013" x="6305.0" y="3202.0" curvePoint="false"/>
 <arcpath id="014" x="6345.0" y="3106.0" curvePoint="false"/>
 <arcpath id="015" x="6345.0" y="3052.0" curvePoint="false"/>
 <arcpath id="016" x="6345.0" y="2956.0" curvePoint="false"/>
 <arcpath id="017" x="6345.0" y="2902.0" curvePoint="false"/>
 <arcpath id="018" x="6705.0" y="2806.0" curvePoint="false"/>
 <arcpath id="019" x="6705.0" y="2752.0" curvePoint="false"/>
 <arcpath id="020" x="6525.0" y="2656.0" curvePoint="false"/>
 <arcpath id="021" x="6525.0" y="2602.0" curvePoint="false"/>
 <arcpath id="022" x="7065.0" y="2506.0" curvePoint="false"/>
 <arcpath id="023" x="7065.0" y="2452.0" curvePoint="false"/>
 <arcpath id="024" x="6665.0" y="2356.0" curvePoint="false"/>
 <arcpath id="025" x="6665.0" y="2302.0" curvePoint="false"/>
 <arcpath id="026" x="6718.0" y="2206.0" curvePoint="false"/>
 <arcpath id="027" x="6718.0" y="2152.0" curvePoint="false"/>
 <arcpath id="028" x="6605.0" y="2056.0" curvePoint="false"/>
 <arcpath id="029" x="6605.0" y="2002.0" curvePoint="false"/>
 <arcpath id="030" x="6145.0" y="1906.0" curvePoint="false"/>
 <arcpath id="031" x="6145.0" y="1852.0" curvePoint="false"/>
 <arcpath id="032" x="5429.0" y="1756.0" curvePoint="false"/>
 <arcpath id="033" x="5429.0" y="1702.0" curvePoint="false"/>
 <arcpath id="034" x="8015.8" y="1606.0" curvePoint="false"/>
 <arcpath id="035" x="8023.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7116.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="7123.2" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="7060.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="7057.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to NOT_Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="NOT_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7116.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="7108.8" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="5396.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="5387.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6667.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6661.857142857143" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="6180.4" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="6178.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="BallInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8023.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8011.0" y="1606.0" curvePoint="false"/>
 <arcpath id="002" x="3725.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3725.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="3725.0" y="1852.0" curvePoint="false"/>
 <arcpath id="005" x="3725.0" y="1906.0" curvePoint="false"/>
 <arcpath id="006" x="4685.0" y="2002.0" curvePoint="false"/>
 <arcpath id="007" x="4685.0" y="2056.0" curvePoint="false"/>
 <arcpath id="008" x="4945.0" y="2152.0" curvePoint="false"/>
 <arcpath id="009" x="4945.0" y="2206.0" curvePoint="false"/>
 <arcpath id="010" x="5145.0" y="2302.0" curvePoint="false"/>
 <arcpath id="011" x="5145.0" y="2356.0" curvePoint="false"/>
 <arcpath id="012" x="5145.0" y="2452.0" curvePoint="false"/>
 <arcpath id="013" x="5145.0" y="2506.0" curvePoint="false"/>
 <arcpath id="014" x="5145.0" y="2602.0" curvePoint="false"/>
 <arcpath id="015" x="5145.0" y="2656.0" curvePoint="false"/>
 <arcpath id="016" x="5145.0" y="2752.0" curvePoint="false"/>
 <arcpath id="017" x="5145.0" y="2806.0" curvePoint="false"/>
 <arcpath id="018" x="3705.0" y="2902.0" curvePoint="false"/>
 <arcpath id="019" x="3705.0" y="2956.0" curvePoint="false"/>
 <arcpath id="020" x="3705.0" y="3052.0" curvePoint="false"/>
 <arcpath id="021" x="3705.0" y="3106.0" curvePoint="false"/>
 <arcpath id="022" x="3945.0" y="3202.0" curvePoint="false"/>
 <arcpath id="023" x="3945.0" y="3256.0" curvePoint="false"/>
 <arcpath id="024" x="3945.0" y="3352.0" curvePoint="false"/>
 <arcpath id="025" x="3945.0" y="3406.0" curvePoint="false"/>
 <arcpath id="026" x="4685.0" y="3502.0" curvePoint="false"/>
 <arcpath id="027" x="4685.0" y="3556.0" curvePoint="false"/>
 <arcpath id="028" x="4965.0" y="3652.0" curvePoint="false"/>
 <arcpath id="029" x="4965.0" y="3706.0" curvePoint="false"/>
 <arcpath id="030" x="4965.0" y="3802.0" curvePoint="false"/>
 <arcpath id="031" x="4965.0" y="3856.0" curvePoint="false"/>
 <arcpath id="032" x="5171.0" y="3952.0" curvePoint="false"/>
 <arcpath id="033" x="5171.0" y="4006.0" curvePoint="false"/>
 <arcpath id="034" x="6175.6" y="4102.0" curvePoint="false"/>
 <arcpath id="035" x="6178.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="NOT_Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7259.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="7250.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="6190.0" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="6178.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInOffGoal to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="Keeper.GKInOffGoal" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4803.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="4806.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="6166.0" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="6178.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6178.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="6180.4" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="6661.857142857143" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="6667.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to BallInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6178.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="6175.6" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="5171.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="5171.0" y="3952.0" curvePoint="false"/>
 <arcpath id="004" x="4965.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="4965.0" y="3802.0" curvePoint="false"/>
 <arcpath id="006" x="4965.0" y="3706.0" curvePoint="false"/>
 <arcpath id="007" x="4965.0" y="3652.0" curvePoint="false"/>
 <arcpath id="008" x="4685.0" y="3556.0" curvePoint="false"/>
 <arcpath id="009" x="4685.0" y="3502.0" curvePoint="false"/>
 <arcpath id="010" x="3945.0" y="3406.0" curvePoint="false"/>
 <arcpath id="011" x="3945.0" y="3352.0" curvePoint="false"/>
 <arcpath id="012" x="3945.0" y="3256.0" curvePoint="false"/>
 <arcpath id="013" x="3945.0" y="3202.0" curvePoint="false"/>
 <arcpath id="014" x="3705.0" y="3106.0" curvePoint="false"/>
 <arcpath id="015" x="3705.0" y="3052.0" curvePoint="false"/>
 <arcpath id="016" x="3705.0" y="2956.0" curvePoint="false"/>
 <arcpath id="017" x="3705.0" y="2902.0" curvePoint="false"/>
 <arcpath id="018" x="5145.0" y="2806.0" curvePoint="false"/>
 <arcpath id="019" x="5145.0" y="2752.0" curvePoint="false"/>
 <arcpath id="020" x="5145.0" y="2656.0" curvePoint="false"/>
 <arcpath id="021" x="5145.0" y="2602.0" curvePoint="false"/>
 <arcpath id="022" x="5145.0" y="2506.0" curvePoint="false"/>
 <arcpath id="023" x="5145.0" y="2452.0" curvePoint="false"/>
 <arcpath id="024" x="5145.0" y="2356.0" curvePoint="false"/>
 <arcpath id="025" x="5145.0" y="2302.0" curvePoint="false"/>
 <arcpath id="026" x="4945.0" y="2206.0" curvePoint="false"/>
 <arcpath id="027" x="4945.0" y="2152.0" curvePoint="false"/>
 <arcpath id="028" x="4685.0" y="2056.0" curvePoint="false"/>
 <arcpath id="029" x="4685.0" y="2002.0" curvePoint="false"/>
 <arcpath id="030" x="3725.0" y="1906.0" curvePoint="false"/>
 <arcpath id="031" x="3725.0" y="1852.0" curvePoint="false"/>
 <arcpath id="032" x="3725.0" y="1756.0" curvePoint="false"/>
 <arcpath id="033" x="3725.0" y="1702.0" curvePoint="false"/>
 <arcpath id="034" x="8011.0" y="1606.0" curvePoint="false"/>
 <arcpath id="035" x="8023.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6178.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="6185.2" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="7048.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="7057.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to NOT_Keeper.GKInOffGoal" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="NOT_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6178.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="6170.8" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="4980.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="4977.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6667.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6655.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="5335.0" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="5323.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="BallInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6783.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="6771.0" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="2785.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="2785.0" y="2206.0" curvePoint="false"/>
 <arcpath id="004" x="2785.0" y="2302.0" curvePoint="false"/>
 <arcpath id="005" x="2785.0" y="2356.0" curvePoint="false"/>
 <arcpath id="006" x="2785.0" y="2452.0" curvePoint="false"/>
 <arcpath id="007" x="2785.0" y="2506.0" curvePoint="false"/>
 <arcpath id="008" x="2785.0" y="2602.0" curvePoint="false"/>
 <arcpath id="009" x="2785.0" y="2656.0" curvePoint="false"/>
 <arcpath id="010" x="2785.0" y="2752.0" curvePoint="false"/>
 <arcpath id="011" x="2785.0" y="2806.0" curvePoint="false"/>
 <arcpath id="012" x="3285.0" y="2902.0" curvePoint="false"/>
 <arcpath id="013" x="3285.0" y="2956.0" curvePoint="false"/>
 <arcpath id="014" x="3285.0" y="3052.0" curvePoint="false"/>
 <arcpath id="015" x="3285.0" y="3106.0" curvePoint="false"/>
 <arcpath id="016" x="3525.0" y="3202.0" curvePoint="false"/>
 <arcpath id="017" x="3525.0" y="3256.0" curvePoint="false"/>
 <arcpath id="018" x="3525.0" y="3352.0" curvePoint="false"/>
 <arcpath id="019" x="3525.0" y="3406.0" curvePoint="false"/>
 <arcpath id="020" x="3525.0" y="3502.0" curvePoint="false"/>
 <arcpath id="021" x="3525.0" y="3556.0" curvePoint="false"/>
 <arcpath id="022" x="3525.0" y="3652.0" curvePoint="false"/>
 <arcpath id="023" x="3525.0" y="3706.0" curvePoint="false"/>
 <arcpath id="024" x="3525.0" y="3802.0" curvePoint="false"/>
 <arcpath id="025" x="3525.0" y="3856.0" curvePoint="false"/>
 <arcpath id="026" x="3525.0" y="3952.0" curvePoint="false"/>
 <arcpath id="027" x="3525.0" y="4006.0" curvePoint="false"/>
 <arcpath id="028" x="5311.0" y="4102.0" curvePoint="false"/>
 <arcpath id="029" x="5323.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="NOT_Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5387.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="5378.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="5320.6" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="5323.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="Keeper.GKInGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6320.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="5325.4" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="5323.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5323.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="5335.0" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="6655.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="6667.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to BallInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5323.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="5311.0" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="3525.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="3525.0" y="3952.0" curvePoint="false"/>
 <arcpath id="004" x="3525.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="3525.0" y="3802.0" curvePoint="false"/>
 <arcpath id="006" x="3525.0" y="3706.0" curvePoint="false"/>
 <arcpath id="007" x="3525.0" y="3652.0" curvePoint="false"/>
 <arcpath id="008" x="3525.0" y="3556.0" curvePoint="false"/>
 <arcpath id="009" x="3525.0" y="3502.0" curvePoint="false"/>
 <arcpath id="010" x="3525.0" y="3406.0" curvePoint="false"/>
 <arcpath id="011" x="3525.0" y="3352.0" curvePoint="false"/>
 <arcpath id="012" x="3525.0" y="3256.0" curvePoint="false"/>
 <arcpath id="013" x="3525.0" y="3202.0" curvePoint="false"/>
 <arcpath id="014" x="3285.0" y="3106.0" curvePoint="false"/>
 <arcpath id="015" x="3285.0" y="3052.0" curvePoint="false"/>
 <arcpath id="016" x="3285.0" y="2956.0" curvePoint="false"/>
 <arcpath id="017" x="3285.0" y="2902.0" curvePoint="false"/>
 <arcpath id="018" x="2785.0" y="2806.0" curvePoint="false"/>
 <arcpath id="019" x="2785.0" y="2752.0" curvePoint="false"/>
 <arcpath id="020" x="2785.0" y="2656.0" curvePoint="false"/>
 <arcpath id="021" x="2785.0" y="2602.0" curvePoint="false"/>
 <arcpath id="022" x="2785.0" y="2506.0" curvePoint="false"/>
 <arcpath id="023" x="2785.0" y="2452.0" curvePoint="false"/>
 <arcpath id="024" x="2785.0" y="2356.0" curvePoint="false"/>
 <arcpath id="025" x="2785.0" y="2302.0" curvePoint="false"/>
 <arcpath id="026" x="2785.0" y="2206.0" curvePoint="false"/>
 <arcpath id="027" x="2785.0" y="2152.0" curvePoint="false"/>
 <arcpath id="028" x="6771.0" y="2056.0" curvePoint="false"/>
 <arcpath id="029" x="6783.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5323.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="5315.8" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="5190.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="5199.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to NOT_Keeper.GKInGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="NOT_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5323.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="5330.2" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="6473.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="6476.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6667.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6665.285714285715" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="6637.4" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="6635.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="BallInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6783.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="6780.6" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="5105.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="5105.0" y="2206.0" curvePoint="false"/>
 <arcpath id="004" x="5445.0" y="2302.0" curvePoint="false"/>
 <arcpath id="005" x="5445.0" y="2356.0" curvePoint="false"/>
 <arcpath id="006" x="5445.0" y="2452.0" curvePoint="false"/>
 <arcpath id="007" x="5445.0" y="2506.0" curvePoint="false"/>
 <arcpath id="008" x="5445.0" y="2602.0" curvePoint="false"/>
 <arcpath id="009" x="5445.0" y="2656.0" curvePoint="false"/>
 <arcpath id="010" x="5445.0" y="2752.0" curvePoint="false"/>
 <arcpath id="011" x="5445.0" y="2806.0" curvePoint="false"/>
 <arcpath id="012" x="6105.0" y="2902.0" curvePoint="false"/>
 <arcpath id="013" x="6105.0" y="2956.0" curvePoint="false"/>
 <arcpath id="014" x="6105.0" y="3052.0" curvePoint="false"/>
 <arcpath id="015" x="6105.0" y="3106.0" curvePoint="false"/>
 <arcpath id="016" x="5965.0" y="3202.0" curvePoint="false"/>
 <arcpath id="017" x="5965.0" y="3256.0" curvePoint="false"/>
 <arcpath id="018" x="5965.0" y="3352.0" curvePoint="false"/>
 <arcpath id="019" x="5965.0" y="3406.0" curvePoint="false"/>
 <arcpath id="020" x="6005.0" y="3502.0" curvePoint="false"/>
 <arcpath id="021" x="6005.0" y="3556.0" curvePoint="false"/>
 <arcpath id="022" x="5365.0" y="3652.0" curvePoint="false"/>
 <arcpath id="023" x="5365.0" y="3706.0" curvePoint="false"/>
 <arcpath id="024" x="5365.0" y="3802.0" curvePoint="false"/>
 <arcpath id="025" x="5365.0" y="3856.0" curvePoint="false"/>
 <arcpath id="026" x="5685.0" y="3952.0" curvePoint="false"/>
 <arcpath id="027" x="5685.0" y="4006.0" curvePoint="false"/>
 <arcpath id="028" x="6632.6" y="4102.0" curvePoint="false"/>
 <arcpath id="029" x="6635.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="NOT_Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5387.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="5390.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="6627.8" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="6635.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7057.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="7054.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="6642.2" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="6635.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6635.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="6637.4" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="6665.285714285715" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="6667.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to BallInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6635.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="6632.6" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="5685.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="5685.0" y="3952.0" curvePoint="false"/>
 <arcpath id="004" x="5365.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="5365.0" y="3802.0" curvePoint="false"/>
 <arcpath id="006" x="5365.0" y="3706.0" curvePoint="false"/>
 <arcpath id="007" x="5365.0" y="3652.0" curvePoint="false"/>
 <arcpath id="008" x="6005.0" y="3556.0" curvePoint="false"/>
 <arcpath id="009" x="6005.0" y="3502.0" curvePoint="false"/>
 <arcpath id="010" x="5965.0" y="3406.0" curvePoint="false"/>
 <arcpath id="011" x="5965.0" y="3352.0" curvePoint="false"/>
 <arcpath id="012" x="5965.0" y="3256.0" curvePoint="false"/>
 <arcpath id="013" x="5965.0" y="3202.0" curvePoint="false"/>
 <arcpath id="014" x="6105.0" y="3106.0" curvePoint="false"/>
 <arcpath id="015" x="6105.0" y="3052.0" curvePoint="false"/>
 <arcpath id="016" x="6105.0" y="2956.0" curvePoint="false"/>
 <arcpath id="017" x="6105.0" y="2902.0" curvePoint="false"/>
 <arcpath id="018" x="5445.0" y="2806.0" curvePoint="false"/>
 <arcpath id="019" x="5445.0" y="2752.0" curvePoint="false"/>
 <arcpath id="020" x="5445.0" y="2656.0" curvePoint="false"/>
 <arcpath id="021" x="5445.0" y="2602.0" curvePoint="false"/>
 <arcpath id="022" x="5445.0" y="2506.0" curvePoint="false"/>
 <arcpath id="023" x="5445.0" y="2452.0" curvePoint="false"/>
 <arcpath id="024" x="5445.0" y="2356.0" curvePoint="false"/>
 <arcpath id="025" x="5445.0" y="2302.0" curvePoint="false"/>
 <arcpath id="026" x="5105.0" y="2206.0" curvePoint="false"/>
 <arcpath id="027" x="5105.0" y="2152.0" curvePoint="false"/>
 <arcpath id="028" x="6780.6" y="2056.0" curvePoint="false"/>
 <arcpath id="029" x="6783.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6635.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="6623.0" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="5202.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="5199.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to NOT_Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="NOT_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6635.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="6647.0" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="7256.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="7259.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6667.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6658.428571428572" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="5747.0" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="5735.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="BallInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6783.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="6775.8" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="2945.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="2945.0" y="2206.0" curvePoint="false"/>
 <arcpath id="004" x="2945.0" y="2302.0" curvePoint="false"/>
 <arcpath id="005" x="2945.0" y="2356.0" curvePoint="false"/>
 <arcpath id="006" x="2945.0" y="2452.0" curvePoint="false"/>
 <arcpath id="007" x="2945.0" y="2506.0" curvePoint="false"/>
 <arcpath id="008" x="2945.0" y="2602.0" curvePoint="false"/>
 <arcpath id="009" x="2945.0" y="2656.0" curvePoint="false"/>
 <arcpath id="010" x="2945.0" y="2752.0" curvePoint="false"/>
 <arcpath id="011" x="2945.0" y="2806.0" curvePoint="false"/>
 <arcpath id="012" x="3445.0" y="2902.0" curvePoint="false"/>
 <arcpath id="013" x="3445.0" y="2956.0" curvePoint="false"/>
 <arcpath id="014" x="3445.0" y="3052.0" curvePoint="false"/>
 <arcpath id="015" x="3445.0" y="3106.0" curvePoint="false"/>
 <arcpath id="016" x="3685.0" y="3202.0" curvePoint="false"/>
 <arcpath id="017" x="3685.0" y="3256.0" curvePoint="false"/>
 <arcpath id="018" x="3685.0" y="3352.0" curvePoint="false"/>
 <arcpath id="019" x="3685.0" y="3406.0" curvePoint="false"/>
 <arcpath id="020" x="3685.0" y="3502.0" curvePoint="false"/>
 <arcpath id="021" x="3685.0" y="3556.0" curvePoint="false"/>
 <arcpath id="022" x="4645.0" y="3652.0" curvePoint="false"/>
 <arcpath id="023" x="4645.0" y="3706.0" curvePoint="false"/>
 <arcpath id="024" x="4645.0" y="3802.0" curvePoint="false"/>
 <arcpath id="025" x="4645.0" y="3856.0" curvePoint="false"/>
 <arcpath id="026" x="4645.0" y="3952.0" curvePoint="false"/>
 <arcpath id="027" x="4645.0" y="4006.0" curvePoint="false"/>
 <arcpath id="028" x="5723.0" y="4102.0" curvePoint="false"/>
 <arcpath id="029" x="5735.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="NOT_Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5387.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="5384.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="5742.2" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="5735.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInOffGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="Keeper.GKInOffGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4803.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="4800.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="5727.8" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="5735.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5735.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="5747.0" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="6658.428571428572" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="6667.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to BallInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5735.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="5723.0" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="4645.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="4645.0" y="3952.0" curvePoint="false"/>
 <arcpath id="004" x="4645.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="4645.0" y="3802.0" curvePoint="false"/>
 <arcpath id="006" x="4645.0" y="3706.0" curvePoint="false"/>
 <arcpath id="007" x="4645.0" y="3652.0" curvePoint="false"/>
 <arcpath id="008" x="3685.0" y="3556.0" curvePoint="false"/>
 <arcpath id="009" x="3685.0" y="3502.0" curvePoint="false"/>
 <arcpath id="010" x="3685.0" y="3406.0" curvePoint="false"/>
 <arcpath id="011" x="3685.0" y="3352.0" curvePoint="false"/>
 <arcpath id="012" x="3685.0" y="3256.0" curvePoint="false"/>
 <arcpath id="013" x="3685.0" y="3202.0" curvePoint="false"/>
 <arcpath id="014" x="3445.0" y="3106.0" curvePoint="false"/>
 <arcpath id="015" x="3445.0" y="3052.0" curvePoint="false"/>
 <arcpath id="016" x="3445.0" y="2956.0" curvePoint="false"/>
 <arcpath id="017" x="3445.0" y="2902.0" curvePoint="false"/>
 <arcpath id="018" x="2945.0" y="2806.0" curvePoint="false"/>
 <arcpath id="019" x="2945.0" y="2752.0" curvePoint="false"/>
 <arcpath id="020" x="2945.0" y="2656.0" curvePoint="false"/>
 <arcpath id="021" x="2945.0" y="2602.0" curvePoint="false"/>
 <arcpath id="022" x="2945.0" y="2506.0" curvePoint="false"/>
 <arcpath id="023" x="2945.0" y="2452.0" curvePoint="false"/>
 <arcpath id="024" x="2945.0" y="2356.0" curvePoint="false"/>
 <arcpath id="025" x="2945.0" y="2302.0" curvePoint="false"/>
 <arcpath id="026" x="2945.0" y="2206.0" curvePoint="false"/>
 <arcpath id="027" x="2945.0" y="2152.0" curvePoint="false"/>
 <arcpath id="028" x="6775.8" y="2056.0" curvePoint="false"/>
 <arcpath id="029" x="6783.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5735.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="5737.4" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="5196.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="5199.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to NOT_Keeper.GKInOffGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="NOT_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5735.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="5732.6" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="4974.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="4977.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInGoal to Keeper.GKLeavesPosition" source="NOT_Keeper.GKInGoal" target="Keeper.GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6476.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6467.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="6625.0" y="3856.0" curvePoint="false"/>
 <arcpath id="003" x="6625.0" y="3802.0" curvePoint="false"/>
 <arcpath id="004" x="6625.0" y="3706.0" curvePoint="false"/>
 <arcpath id="005" x="6625.0" y="3652.0" curvePoint="false"/>
 <arcpath id="006" x="6405.0" y="3556.0" curvePoint="false"/>
 <arcpath id="007" x="6405.0" y="3502.0" curvePoint="false"/>
 <arcpath id="008" x="6423.0" y="3406.0" curvePoint="false"/>
 <arcpath id="009" x="6423.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.GKLeavesPosition" source="Keeper.GKInPosition" target="Keeper.GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6723.0" y="3225.0" curvePoint="false"/>
 <arcpath id="001" x="6723.0" y="3256.0" curvePoint="false"/>
 <arcpath id="002" x="6420.0" y="3352.0" curvePoint="false"/>
 <arcpath id="003" x="6423.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKLeavesPosition to NOT_Keeper.GKInGoal" source="Keeper.GKLeavesPosition" target="NOT_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6423.0" y="3375.0" curvePoint="false"/>
 <arcpath id="001" x="6423.0" y="3406.0" curvePoint="false"/>
 <arcpath id="002" x="6405.0" y="3502.0" curvePoint="false"/>
 <arcpath id="003" x="6405.0" y="3556.0" curvePoint="false"/>
 <arcpath id="004" x="6625.0" y="3652.0" curvePoint="false"/>
 <arcpath id="005" x="6625.0" y="3706.0" curvePoint="false"/>
 <arcpath id="006" x="6625.0" y="3802.0" curvePoint="false"/>
 <arcpath id="007" x="6625.0" y="3856.0" curvePoint="false"/>
 <arcpath id="008" x="6467.0" y="3952.0" curvePoint="false"/>
 <arcpath id="009" x="6476.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKLeavesPosition to NOT_Keeper.GKInPosition" source="Keeper.GKLeavesPosition" target="NOT_Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6423.0" y="3375.0" curvePoint="false"/>
 <arcpath id="001" x="6426.0" y="3352.0" curvePoint="false"/>
 <arcpath id="002" x="6904.0" y="3256.0" curvePoint="false"/>
 <arcpath id="003" x="6904.0" y="3225.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.BallMovesAwayFromGK" source="NOT_Keeper.GKHasBall" target="Keeper.BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6325.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="6325.0" y="2510.0" curvePoint="false"/>
 <arcpath id="003" x="9445.0" y="2510.0" curvePoint="false"/>
 <arcpath id="004" x="9445.0" y="2602.0" curvePoint="false"/>
 <arcpath id="005" x="9445.0" y="2656.0" curvePoint="false"/>
 <arcpath id="006" x="9445.0" y="2752.0" curvePoint="false"/>
 <arcpath id="007" x="9445.0" y="2806.0" curvePoint="false"/>
 <arcpath id="008" x="9445.0" y="2902.0" curvePoint="false"/>
 <arcpath id="009" x="9445.0" y="2956.0" curvePoint="false"/>
 <arcpath id="010" x="9445.0" y="3052.0" curvePoint="false"/>
 <arcpath id="011" x="9445.0" y="3106.0" curvePoint="false"/>
 <arcpath id="012" x="9445.0" y="3202.0" curvePoint="false"/>
 <arcpath id="013" x="9445.0" y="3256.0" curvePoint="false"/>
 <arcpath id="014" x="9445.0" y="3352.0" curvePoint="false"/>
 <arcpath id="015" x="9445.0" y="3406.0" curvePoint="false"/>
 <arcpath id="016" x="9445.0" y="3502.0" curvePoint="false"/>
 <arcpath id="017" x="9445.0" y="3556.0" curvePoint="false"/>
 <arcpath id="018" x="9445.0" y="3652.0" curvePoint="false"/>
 <arcpath id="019" x="9445.0" y="3706.0" curvePoint="false"/>
 <arcpath id="020" x="9445.0" y="3802.0" curvePoint="false"/>
 <arcpath id="021" x="9445.0" y="3856.0" curvePoint="false"/>
 <arcpath id="022" x="9453.0" y="3952.0" curvePoint="false"/>
 <arcpath id="023" x="9453.0" y="4006.0" curvePoint="false"/>
 <arcpath id="024" x="9626.0" y="4102.0" curvePoint="false"/>
 <arcpath id="025" x="9623.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to Keeper.BallMovesAwayFromGK" source="NOT_BallStopped" target="Keeper.BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12128.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="12128.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="9632.0" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="9623.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.BallMovesAwayFromGK" source="Keeper.GKClose2Ball" target="Keeper.BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6667.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6679.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="9614.0" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="9623.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallMovesAwayFromGK to NOT_Keeper.GKHasBall" source="Keeper.BallMovesAwayFromGK" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9623.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="9626.0" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="9453.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="9453.0" y="3952.0" curvePoint="false"/>
 <arcpath id="004" x="9445.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="9445.0" y="3802.0" curvePoint="false"/>
 <arcpath id="006" x="9445.0" y="3706.0" curvePoint="false"/>
 <arcpath id="007" x="9445.0" y="3652.0" curvePoint="false"/>
 <arcpath id="008" x="9445.0" y="3556.0" curvePoint="false"/>
 <arcpath id="009" x="9445.0" y="3502.0" curvePoint="false"/>
 <arcpath id="010" x="9445.0" y="3406.0" curvePoint="false"/>
 <arcpath id="011" x="9445.0" y="3352.0" curvePoint="false"/>
 <arcpath id="012" x="9445.0" y="3256.0" curvePoint="false"/>
 <arcpath id="013" x="9445.0" y="3202.0" curvePoint="false"/>
 <arcpath id="014" x="9445.0" y="3106.0" curvePoint="false"/>
 <arcpath id="015" x="9445.0" y="3052.0" curvePoint="false"/>
 <arcpath id="016" x="9445.0" y="2956.0" curvePoint="false"/>
 <arcpath id="017" x="9445.0" y="2902.0" curvePoint="false"/>
 <arcpath id="018" x="9445.0" y="2806.0" curvePoint="false"/>
 <arcpath id="019" x="9445.0" y="2752.0" curvePoint="false"/>
 <arcpath id="020" x="9445.0" y="2656.0" curvePoint="false"/>
 <arcpath id="021" x="9445.0" y="2602.0" curvePoint="false"/>
 <arcpath id="022" x="9445.0" y="2510.0" curvePoint="false"/>
 <arcpath id="023" x="6325.0" y="2510.0" curvePoint="false"/>
 <arcpath id="024" x="6325.0" y="2506.0" curvePoint="false"/>
 <arcpath id="025" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallMovesAwayFromGK to NOT_BallStopped" source="Keeper.BallMovesAwayFromGK" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9623.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="9632.0" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="12128.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="12128.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallMovesAwayFromGK to NOT_Keeper.GKClose2Ball" source="Keeper.BallMovesAwayFromGK" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9623.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="9620.0" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="6857.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="6848.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="BallMoving2Goal to Keeper.GKStartsMoving" source="BallMoving2Goal" target="Keeper.GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7743.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="7731.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="103.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="103.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStopped to Keeper.GKStartsMoving" source="Keeper.GKStopped" target="Keeper.GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4303.0" y="7275.0" curvePoint="false"/>
 <arcpath id="001" x="4297.0" y="7252.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="7156.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="7102.0" curvePoint="false"/>
 <arcpath id="004" x="65.0" y="7006.0" curvePoint="false"/>
 <arcpath id="005" x="65.0" y="6952.0" curvePoint="false"/>
 <arcpath id="006" x="65.0" y="6856.0" curvePoint="false"/>
 <arcpath id="007" x="65.0" y="6802.0" curvePoint="false"/>
 <arcpath id="008" x="65.0" y="6706.0" curvePoint="false"/>
 <arcpath id="009" x="65.0" y="6652.0" curvePoint="false"/>
 <arcpath id="010" x="65.0" y="6556.0" curvePoint="false"/>
 <arcpath id="011" x="65.0" y="6502.0" curvePoint="false"/>
 <arcpath id="012" x="65.0" y="6406.0" curvePoint="false"/>
 <arcpath id="013" x="65.0" y="6352.0" curvePoint="false"/>
 <arcpath id="014" x="65.0" y="6256.0" curvePoint="false"/>
 <arcpath id="015" x="65.0" y="6202.0" curvePoint="false"/>
 <arcpath id="016" x="65.0" y="6106.0" curvePoint="false"/>
 <arcpath id="017" x="65.0" y="6052.0" curvePoint="false"/>
 <arcpath id="018" x="65.0" y="5956.0" curvePoint="false"/>
 <arcpath id="019" x="65.0" y="5902.0" curvePoint="false"/>
 <arcpath id="020" x="65.0" y="5806.0" curvePoint="false"/>
 <arcpath id="021" x="65.0" y="5752.0" curvePoint="false"/>
 <arcpath id="022" x="65.0" y="5656.0" curvePoint="false"/>
 <arcpath id="023" x="65.0" y="5602.0" curvePoint="false"/>
 <arcpath id="024" x="65.0" y="5506.0" curvePoint="false"/>
 <arcpath id="025" x="65.0" y="5452.0" curvePoint="false"/>
 <arcpath id="026" x="65.0" y="5356.0" curvePoint="false"/>
 <arcpath id="027" x="65.0" y="5302.0" curvePoint="false"/>
 <arcpath id="028" x="65.0" y="5206.0" curvePoint="false"/>
 <arcpath id="029" x="65.0" y="5152.0" curvePoint="false"/>
 <arcpath id="030" x="65.0" y="5056.0" curvePoint="false"/>
 <arcpath id="031" x="65.0" y="5002.0" curvePoint="false"/>
 <arcpath id="032" x="65.0" y="4906.0" curvePoint="false"/>
 <arcpath id="033" x="65.0" y="4852.0" curvePoint="false"/>
 <arcpath id="034" x="65.0" y="4756.0" curvePoint="false"/>
 <arcpath id="035" x="65.0" y="4702.0" curvePoint="false"/>
 <arcpath id="036" x="65.0" y="4606.0" curvePoint="false"/>
 <arcpath id="037" x="65.0" y="4552.0" curvePoint="false"/>
 <arcpath id="038" x="65.0" y="4456.0" curvePoint="false"/>
 <arcpath id="039" x="65.0" y="4402.0" curvePoint="false"/>
 <arcpath id="040" x="65.0" y="4306.0" curvePoint="false"/>
 <arcpath id="041" x="65.0" y="4252.0" curvePoint="false"/>
 <arcpath id="042" x="65.0" y="4156.0" curvePoint="false"/>
 <arcpath id="043" x="65.0" y="4102.0" curvePoint="false"/>
 <arcpath id="044" x="65.0" y="4006.0" curvePoint="false"/>
 <arcpath id="045" x="65.0" y="3952.0" curvePoint="false"/>
 <arcpath id="046" x="65.0" y="3856.0" curvePoint="false"/>
 <arcpath id="047" x="65.0" y="3802.0" curvePoint="false"/>
 <arcpath id="048" x="65.0" y="3706.0" curvePoint="false"/>
 <arcpath id="049" x="65.0" y="3652.0" curvePoint="false"/>
 <arcpath id="050" x="65.0" y="3556.0" curvePoint="false"/>
 <arcpath id="051" x="65.0" y="3502.0" curvePoint="false"/>
 <arcpath id="052" x="65.0" y="3406.0" curvePoint="false"/>
 <arcpath id="053" x="65.0" y="3352.0" curvePoint="false"/>
 <arcpath id="054" x="65.0" y="3256.0" curvePoint="false"/>
 <arcpath id="055" x="65.0" y="3202.0" curvePoint="false"/>
 <arcpath id="056" x="65.0" y="3106.0" curvePoint="false"/>
 <arcpath id="057" x="65.0" y="3052.0" curvePoint="false"/>
 <arcpath id="058" x="65.0" y="2956.0" curvePoint="false"/>
 <arcpath id="059" x="65.0" y="2902.0" curvePoint="false"/>
 <arcpath id="060" x="65.0" y="2806.0" curvePoint="false"/>
 <arcpath id="061" x="65.0" y="2752.0" curvePoint="false"/>
 <arcpath id="062" x="100.0" y="2656.0" curvePoint="false"/>
 <arcpath id="063" x="103.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStartsMoving to BallMoving2Goal" source="Keeper.GKStartsMoving" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="103.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="103.0" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="7731.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="7743.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStartsMoving to NOT_Keeper.GKStopped" source="Keeper.GKStartsMoving" target="NOT_Keeper.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="103.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="106.0" y="2656.0" curvePoint="false"/>
 <arcpath id="002" x="125.0" y="2752.0" curvePoint="false"/>
 <arcpath id="003" x="125.0" y="2806.0" curvePoint="false"/>
 <arcpath id="004" x="125.0" y="2902.0" curvePoint="false"/>
 <arcpath id="005" x="125.0" y="2956.0" curvePoint="false"/>
 <arcpath id="006" x="125.0" y="3052.0" curvePoint="false"/>
 <arcpath id="007" x="125.0" y="3106.0" curvePoint="false"/>
 <arcpath id="008" x="125.0" y="3202.0" curvePoint="false"/>
 <arcpath id="009" x="125.0" y="3256.0" curvePoint="false"/>
 <arcpath id="010" x="125.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="125.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="125.0" y="3502.0" curvePoint="false"/>
 <arcpath id="013" x="125.0" y="3556.0" curvePoint="false"/>
 <arcpath id="014" x="125.0" y="3652.0" curvePoint="false"/>
 <arcpath id="015" x="125.0" y="3706.0" curvePoint="false"/>
 <arcpath id="016" x="125.0" y="3802.0" curvePoint="false"/>
 <arcpath id="017" x="125.0" y="3856.0" curvePoint="false"/>
 <arcpath id="018" x="125.0" y="3952.0" curvePoint="false"/>
 <arcpath id="019" x="125.0" y="4006.0" curvePoint="false"/>
 <arcpath id="020" x="125.0" y="4102.0" curvePoint="false"/>
 <arcpath id="021" x="125.0" y="4156.0" curvePoint="false"/>
 <arcpath id="022" x="125.0" y="4252.0" curvePoint="false"/>
 <arcpath id="023" x="125.0" y="4306.0" curvePoint="false"/>
 <arcpath id="024" x="125.0" y="4402.0" curvePoint="false"/>
 <arcpath id="025" x="125.0" y="4456.0" curvePoint="false"/>
 <arcpath id="026" x="125.0" y="4552.0" curvePoint="false"/>
 <arcpath id="027" x="125.0" y="4606.0" curvePoint="false"/>
 <arcpath id="028" x="125.0" y="4702.0" curvePoint="false"/>
 <arcpath id="029" x="125.0" y="4756.0" curvePoint="false"/>
 <arcpath id="030" x="125.0" y="4852.0" curvePoint="false"/>
 <arcpath id="031" x="125.0" y="4906.0" curvePoint="false"/>
 <arcpath id="032" x="125.0" y="5002.0" curvePoint="false"/>
 <arcpath id="033" x="125.0" y="5056.0" curvePoint="false"/>
 <arcpath id="034" x="125.0" y="5152.0" curvePoint="false"/>
 <arcpath id="035" x="125.0" y="5206.0" curvePoint="false"/>
 <arcpath id="036" x="125.0" y="5302.0" curvePoint="false"/>
 <arcpath id="037" x="125.0" y="5356.0" curvePoint="false"/>
 <arcpath id="038" x="125.0" y="5452.0" curvePoint="false"/>
 <arcpath id="039" x="125.0" y="5506.0" curvePoint="false"/>
 <arcpath id="040" x="125.0" y="5602.0" curvePoint="false"/>
 <arcpath id="041" x="125.0" y="5656.0" curvePoint="false"/>
 <arcpath id="042" x="125.0" y="5752.0" curvePoint="false"/>
 <arcpath id="043" x="125.0" y="5806.0" curvePoint="false"/>
 <arcpath id="044" x="125.0" y="5902.0" curvePoint="false"/>
 <arcpath id="045" x="125.0" y="5956.0" curvePoint="false"/>
 <arcpath id="046" x="125.0" y="6052.0" curvePoint="false"/>
 <arcpath id="047" x="125.0" y="6106.0" curvePoint="false"/>
 <arcpath id="048" x="4365.0" y="6202.0" curvePoint="false"/>
 <arcpath id="049" x="4365.0" y="6256.0" curvePoint="false"/>
 <arcpath id="050" x="4365.0" y="6352.0" curvePoint="false"/>
 <arcpath id="051" x="4365.0" y="6406.0" curvePoint="false"/>
 <arcpath id="052" x="4365.0" y="6502.0" curvePoint="false"/>
 <arcpath id="053" x="4365.0" y="6556.0" curvePoint="false"/>
 <arcpath id="054" x="4365.0" y="6652.0" curvePoint="false"/>
 <arcpath id="055" x="4365.0" y="6706.0" curvePoint="false"/>
 <arcpath id="056" x="4365.0" y="6802.0" curvePoint="false"/>
 <arcpath id="057" x="4365.0" y="6856.0" curvePoint="false"/>
 <arcpath id="058" x="4365.0" y="6952.0" curvePoint="false"/>
 <arcpath id="059" x="4365.0" y="7006.0" curvePoint="false"/>
 <arcpath id="060" x="4365.0" y="7102.0" curvePoint="false"/>
 <arcpath id="061" x="4365.0" y="7156.0" curvePoint="false"/>
 <arcpath id="062" x="4460.0" y="7252.0" curvePoint="false"/>
 <arcpath id="063" x="4463.0" y="7275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GameStart to Keeper.GameEnds" source="Keeper.GameStart" target="Keeper.GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6703.0" y="225.0" curvePoint="false"/>
 <arcpath id="001" x="6703.0" y="256.0" curvePoint="false"/>
 <arcpath id="002" x="6703.0" y="352.0" curvePoint="false"/>
 <arcpath id="003" x="6703.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GameOver to Keeper.GameEnds" source="NOT_Keeper.GameOver" target="Keeper.GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5476.0" y="6225.0" curvePoint="false"/>
 <arcpath id="001" x="5473.0" y="6202.0" curvePoint="false"/>
 <arcpath id="002" x="5565.0" y="6106.0" curvePoint="false"/>
 <arcpath id="003" x="5565.0" y="6052.0" curvePoint="false"/>
 <arcpath id="004" x="5565.0" y="5956.0" curvePoint="false"/>
 <arcpath id="005" x="5565.0" y="5902.0" curvePoint="false"/>
 <arcpath id="006" x="5565.0" y="5806.0" curvePoint="false"/>
 <arcpath id="007" x="5565.0" y="5752.0" curvePoint="false"/>
 <arcpath id="008" x="5565.0" y="5656.0" curvePoint="false"/>
 <arcpath id="009" x="5565.0" y="5602.0" curvePoint="false"/>
 <arcpath id="010" x="5565.0" y="5506.0" curvePoint="false"/>
 <arcpath id="011" x="5565.0" y="5452.0" curvePoint="false"/>
 <arcpath id="012" x="5565.0" y="5356.0" curvePoint="false"/>
 <arcpath id="013" x="5565.0" y="5302.0" curvePoint="false"/>
 <arcpath id="014" x="5565.0" y="5206.0" curvePoint="false"/>
 <arcpath id="015" x="5565.0" y="5152.0" curvePoint="false"/>
 <arcpath id="016" x="6125.0" y="5056.0" curvePoint="false"/>
 <arcpath id="017" x="6125.0" y="5002.0" curvePoint="false"/>
 <arcpath id="018" x="6125.0" y="4906.0" curvePoint="false"/>
 <arcpath id="019" x="6125.0" y="4852.0" curvePoint="false"/>
 <arcpath id="020" x="6125.0" y="4756.0" curvePoint="false"/>
 <arcpath id="021" x="6125.0" y="4702.0" curvePoint="false"/>
 <arcpath id="022" x="6125.0" y="4606.0" curvePoint="false"/>
 <arcpath id="023" x="6125.0" y="4552.0" curvePoint="false"/>
 <arcpath id="024" x="6565.0" y="4456.0" curvePoint="false"/>
 <arcpath id="025" x="6565.0" y="4402.0" curvePoint="false"/>
 <arcpath id="026" x="6565.0" y="4306.0" curvePoint="false"/>
 <arcpath id="027" x="6565.0" y="4252.0" curvePoint="false"/>
 <arcpath id="028" x="7569.0" y="4156.0" curvePoint="false"/>
 <arcpath id="029" x="7569.0" y="4102.0" curvePoint="false"/>
 <arcpath id="030" x="7481.0" y="4006.0" curvePoint="false"/>
 <arcpath id="031" x="7481.0" y="3952.0" curvePoint="false"/>
 <arcpath id="032" x="7065.0" y="3856.0" curvePoint="false"/>
 <arcpath id="033" x="7065.0" y="3802.0" curvePoint="false"/>
 <arcpath id="034" x="7065.0" y="3706.0" curvePoint="false"/>
 <arcpath id="035" x="7065.0" y="3652.0" curvePoint="false"/>
 <arcpath id="036" x="7745.0" y="3556.0" curvePoint="false"/>
 <arcpath id="037" x="7745.0" y="3502.0" curvePoint="false"/>
 <arcpath id="038" x="7745.0" y="3406.0" curvePoint="false"/>
 <arcpath id="039" x="7745.0" y="3352.0" curvePoint="false"/>
 <arcpath id="040" x="7745.0" y="3256.0" curvePoint="false"/>
 <arcpath id="041" x="7745.0" y="3202.0" curvePoint="false"/>
 <arcpath id="042" x="7745.0" y="3106.0" curvePoint="false"/>
 <arcpath id="043" x="7745.0" y="3052.0" curvePoint="false"/>
 <arcpath id="044" x="7745.0" y="2956.0" curvePoint="false"/>
 <arcpath id="045" x="7745.0" y="2902.0" curvePoint="false"/>
 <arcpath id="046" x="6965.0" y="2806.0" curvePoint="false"/>
 <arcpath id="047" x="6965.0" y="2752.0" curvePoint="false"/>
 <arcpath id="048" x="7465.0" y="2656.0" curvePoint="false"/>
 <arcpath id="049" x="7465.0" y="2602.0" curvePoint="false"/>
 <arcpath id="050" x="7225.0" y="2506.0" curvePoint="false"/>
 <arcpath id="051" x="7225.0" y="2452.0" curvePoint="false"/>
 <arcpath id="052" x="7685.0" y="2356.0" curvePoint="false"/>
 <arcpath id="053" x="7685.0" y="2302.0" curvePoint="false"/>
 <arcpath id="054" x="7685.0" y="2206.0" curvePoint="false"/>
 <arcpath id="055" x="7685.0" y="2152.0" curvePoint="false"/>
 <arcpath id="056" x="7685.0" y="2056.0" curvePoint="false"/>
 <arcpath id="057" x="7685.0" y="2002.0" curvePoint="false"/>
 <arcpath id="058" x="7945.0" y="1906.0" curvePoint="false"/>
 <arcpath id="059" x="7945.0" y="1852.0" curvePoint="false"/>
 <arcpath id="060" x="8405.0" y="1756.0" curvePoint="false"/>
 <arcpath id="061" x="8405.0" y="1702.0" curvePoint="false"/>
 <arcpath id="062" x="8885.0" y="1606.0" curvePoint="false"/>
 <arcpath id="063" x="8885.0" y="1552.0" curvePoint="false"/>
 <arcpath id="064" x="8885.0" y="1456.0" curvePoint="false"/>
 <arcpath id="065" x="8885.0" y="1402.0" curvePoint="false"/>
 <arcpath id="066" x="8885.0" y="1306.0" curvePoint="false"/>
 <arcpath id="067" x="8885.0" y="1252.0" curvePoint="false"/>
 <arcpath id="068" x="9005.0" y="1156.0" curvePoint="false"/>
 <arcpath id="069" x="9005.0" y="1102.0" curvePoint="false"/>
 <arcpath id="070" x="9465.0" y="1006.0" curvePoint="false"/>
 <arcpath id="071" x="9465.0" y="952.0" curvePoint="false"/>
 <arcpath id="072" x="9465.0" y="856.0" curvePoint="false"/>
 <arcpath id="073" x="9465.0" y="802.0" curvePoint="false"/>
 <arcpath id="074" x="9465.0" y="710.0" curvePoint="false"/>
 <arcpath id="075" x="6425.0" y="710.0" curvePoint="false"/>
 <arcpath id="076" x="6425.0" y="706.0" curvePoint="false"/>
 <arcpath id="077" x="6425.0" y="652.0" curvePoint="false"/>
 <arcpath id="078" x="6425.0" y="556.0" curvePoint="false"/>
 <arcpath id="079" x="6425.0" y="502.0" curvePoint="false"/>
 <arcpath id="080" x="6700.0" y="406.0" curvePoint="false"/>
 <arcpath id="081" x="6703.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GameEnds to Keeper.GameStart" source="Keeper.GameEnds" target="Keeper.GameStart"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6703.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="6703.0" y="352.0" curvePoint="false"/>
 <arcpath id="002" x="6703.0" y="256.0" curvePoint="false"/>
 <arcpath id="003" x="6703.0" y="225.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GameEnds to Keeper.GameOver" source="Keeper.GameEnds" target="Keeper.GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6703.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="6706.0" y="406.0" curvePoint="false"/>
 <arcpath id="002" x="6465.0" y="502.0" curvePoint="false"/>
 <arcpath id="003" x="6465.0" y="556.0" curvePoint="false"/>
 <arcpath id="004" x="6465.0" y="652.0" curvePoint="false"/>
 <arcpath id="005" x="6465.0" y="706.0" curvePoint="false"/>
 <arcpath id="006" x="6465.0" y="714.0" curvePoint="false"/>
 <arcpath id="007" x="9505.0" y="714.0" curvePoint="false"/>
 <arcpath id="008" x="9505.0" y="802.0" curvePoint="false"/>
 <arcpath id="009" x="9505.0" y="856.0" curvePoint="false"/>
 <arcpath id="010" x="9505.0" y="952.0" curvePoint="false"/>
 <arcpath id="011" x="9505.0" y="1006.0" curvePoint="false"/>
 <arcpath id="012" x="9045.0" y="1102.0" curvePoint="false"/>
 <arcpath id="013" x="9045.0" y="1156.0" curvePoint="false"/>
 <arcpath id="014" x="8925.0" y="1252.0" curvePoint="false"/>
 <arcpath id="015" x="8925.0" y="1306.0" curvePoint="false"/>
 <arcpath id="016" x="8925.0" y="1402.0" curvePoint="false"/>
 <arcpath id="017" x="8925.0" y="1456.0" curvePoint="false"/>
 <arcpath id="018" x="8925.0" y="1552.0" curvePoint="false"/>
 <arcpath id="019" x="8925.0" y="1606.0" curvePoint="false"/>
 <arcpath id="020" x="8445.0" y="1702.0" curvePoint="false"/>
 <arcpath id="021" x="8445.0" y="1756.0" curvePoint="false"/>
 <arcpath id="022" x="7985.0" y="1852.0" curvePoint="false"/>
 <arcpath id="023" x="7985.0" y="1906.0" curvePoint="false"/>
 <arcpath id="024" x="7725.0" y="2002.0" curvePoint="false"/>
 <arcpath id="025" x="7725.0" y="2056.0" curvePoint="false"/>
 <arcpath id="026" x="7725.0" y="2152.0" curvePoint="false"/>
 <arcpath id="027" x="7725.0" y="2206.0" curvePoint="false"/>
 <arcpath id="028" x="7725.0" y="2302.0" curvePoint="false"/>
 <arcpath id="029" x="7725.0" y="2356.0" curvePoint="false"/>
 <arcpath id="030" x="7265.0" y="2452.0" curvePoint="false"/>
 <arcpath id="031" x="7265.0" y="2506.0" curvePoint="false"/>
 <arcpath id="032" x="8285.0" y="2602.0" curvePoint="false"/>
 <arcpath id="033" x="8285.0" y="2656.0" curvePoint="false"/>
 <arcpath id="034" x="8285.0" y="2752.0" curvePoint="false"/>
 <arcpath id="035" x="8285.0" y="2806.0" curvePoint="false"/>
 <arcpath id="036" x="8285.0" y="2902.0" curvePoint="false"/>
 <arcpath id="037" x="8285.0" y="2956.0" curvePoint="false"/>
 <arcpath id="038" x="8285.0" y="3052.0" curvePoint="false"/>
 <arcpath id="039" x="8285.0" y="3106.0" curvePoint="false"/>
 <arcpath id="040" x="8285.0" y="3202.0" curvePoint="false"/>
 <arcpath id="041" x="8285.0" y="3256.0" curvePoint="false"/>
 <arcpath id="042" x="8285.0" y="3352.0" curvePoint="false"/>
 <arcpath id="043" x="8285.0" y="3406.0" curvePoint="false"/>
 <arcpath id="044" x="8285.0" y="3502.0" curvePoint="false"/>
 <arcpath id="045" x="8285.0" y="3556.0" curvePoint="false"/>
 <arcpath id="046" x="7125.0" y="3652.0" curvePoint="false"/>
 <arcpath id="047" x="7125.0" y="3706.0" curvePoint="false"/>
 <arcpath id="048" x="7505.0" y="3802.0" curvePoint="false"/>
 <arcpath id="049" x="7505.0" y="3856.0" curvePoint="false"/>
 <arcpath id="050" x="7505.0" y="3952.0" curvePoint="false"/>
 <arcpath id="051" x="7505.0" y="4006.0" curvePoint="false"/>
 <arcpath id="052" x="7579.0" y="4102.0" curvePoint="false"/>
 <arcpath id="053" x="7579.0" y="4156.0" curvePoint="false"/>
 <arcpath id="054" x="6605.0" y="4252.0" curvePoint="false"/>
 <arcpath id="055" x="6605.0" y="4306.0" curvePoint="false"/>
 <arcpath id="056" x="6605.0" y="4402.0" curvePoint="false"/>
 <arcpath id="057" x="6605.0" y="4456.0" curvePoint="false"/>
 <arcpath id="058" x="6165.0" y="4552.0" curvePoint="false"/>
 <arcpath id="059" x="6165.0" y="4606.0" curvePoint="false"/>
 <arcpath id="060" x="6165.0" y="4702.0" curvePoint="false"/>
 <arcpath id="061" x="6165.0" y="4756.0" curvePoint="false"/>
 <arcpath id="062" x="6165.0" y="4852.0" curvePoint="false"/>
 <arcpath id="063" x="6165.0" y="4906.0" curvePoint="false"/>
 <arcpath id="064" x="6165.0" y="5002.0" curvePoint="false"/>
 <arcpath id="065" x="6165.0" y="5056.0" curvePoint="false"/>
 <arcpath id="066" x="5605.0" y="5152.0" curvePoint="false"/>
 <arcpath id="067" x="5605.0" y="5206.0" curvePoint="false"/>
 <arcpath id="068" x="5605.0" y="5302.0" curvePoint="false"/>
 <arcpath id="069" x="5605.0" y="5356.0" curvePoint="false"/>
 <arcpath id="070" x="5605.0" y="5452.0" curvePoint="false"/>
 <arcpath id="071" x="5605.0" y="5506.0" curvePoint="false"/>
 <arcpath id="072" x="5605.0" y="5602.0" curvePoint="false"/>
 <arcpath id="073" x="5605.0" y="5656.0" curvePoint="false"/>
 <arcpath id="074" x="5605.0" y="5752.0" curvePoint="false"/>
 <arcpath id="075" x="5605.0" y="5806.0" curvePoint="false"/>
 <arcpath id="076" x="5605.0" y="5902.0" curvePoint="false"/>
 <arcpath id="077" x="5605.0" y="5956.0" curvePoint="false"/>
 <arcpath id="078" x="5605.0" y="6052.0" curvePoint="false"/>
 <arcpath id="079" x="5605.0" y="6106.0" curvePoint="false"/>
 <arcpath id="080" x="5320.0" y="6202.0" curvePoint="false"/>
 <arcpath id="081" x="5323.0" y="6225.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.GKLosesSightOfBall" source="NOT_Keeper.GKHasBall" target="Keeper.GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6323.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="9203.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="9203.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.GKLosesSightOfBall" source="Keeper.GKSeeBall" target="Keeper.GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9103.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="9091.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="9125.0" y="3856.0" curvePoint="false"/>
 <arcpath id="003" x="9125.0" y="3802.0" curvePoint="false"/>
 <arcpath id="004" x="9125.0" y="3706.0" curvePoint="false"/>
 <arcpath id="005" x="9125.0" y="3652.0" curvePoint="false"/>
 <arcpath id="006" x="9125.0" y="3556.0" curvePoint="false"/>
 <arcpath id="007" x="9125.0" y="3502.0" curvePoint="false"/>
 <arcpath id="008" x="9125.0" y="3406.0" curvePoint="false"/>
 <arcpath id="009" x="9125.0" y="3352.0" curvePoint="false"/>
 <arcpath id="010" x="9125.0" y="3256.0" curvePoint="false"/>
 <arcpath id="011" x="9125.0" y="3202.0" curvePoint="false"/>
 <arcpath id="012" x="9125.0" y="3106.0" curvePoint="false"/>
 <arcpath id="013" x="9125.0" y="3052.0" curvePoint="false"/>
 <arcpath id="014" x="9125.0" y="2956.0" curvePoint="false"/>
 <arcpath id="015" x="9125.0" y="2902.0" curvePoint="false"/>
 <arcpath id="016" x="9125.0" y="2806.0" curvePoint="false"/>
 <arcpath id="017" x="9125.0" y="2752.0" curvePoint="false"/>
 <arcpath id="018" x="9200.0" y="2656.0" curvePoint="false"/>
 <arcpath id="019" x="9203.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKLosesSightOfBall to NOT_Keeper.GKHasBall" source="Keeper.GKLosesSightOfBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9203.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="9203.0" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="6323.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKLosesSightOfBall to NOT_Keeper.GKSeeBall" source="Keeper.GKLosesSightOfBall" target="NOT_Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9203.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="9206.0" y="2656.0" curvePoint="false"/>
 <arcpath id="002" x="9245.0" y="2752.0" curvePoint="false"/>
 <arcpath id="003" x="9245.0" y="2806.0" curvePoint="false"/>
 <arcpath id="004" x="9245.0" y="2902.0" curvePoint="false"/>
 <arcpath id="005" x="9245.0" y="2956.0" curvePoint="false"/>
 <arcpath id="006" x="9245.0" y="3052.0" curvePoint="false"/>
 <arcpath id="007" x="9245.0" y="3106.0" curvePoint="false"/>
 <arcpath id="008" x="9245.0" y="3202.0" curvePoint="false"/>
 <arcpath id="009" x="9245.0" y="3256.0" curvePoint="false"/>
 <arcpath id="010" x="9245.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="9245.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="9245.0" y="3502.0" curvePoint="false"/>
 <arcpath id="013" x="9245.0" y="3556.0" curvePoint="false"/>
 <arcpath id="014" x="9245.0" y="3652.0" curvePoint="false"/>
 <arcpath id="015" x="9245.0" y="3706.0" curvePoint="false"/>
 <arcpath id="016" x="9245.0" y="3802.0" curvePoint="false"/>
 <arcpath id="017" x="9245.0" y="3856.0" curvePoint="false"/>
 <arcpath id="018" x="9260.0" y="3952.0" curvePoint="false"/>
 <arcpath id="019" x="9263.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKSeeBall to Keeper.GKSeesBallAgain" source="NOT_Keeper.GKSeeBall" target="Keeper.GKSeesBallAgain"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9263.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="9263.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="7710.0" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="7707.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeesBallAgain to Keeper.GKSeeBall" source="Keeper.GKSeesBallAgain" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7707.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="7704.0" y="4102.0" curvePoint="false"/>
 <arcpath id="002" x="9109.0" y="4006.0" curvePoint="false"/>
 <arcpath id="003" x="9103.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Back.DefNoBall to Back.AttackerShakesOffMarker" source="Back.DefNoBall" target="Back.AttackerShakesOffMarker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6763.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6763.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="6625.0" y="2356.0" curvePoint="false"/>
 <arcpath id="003" x="6625.0" y="2302.0" curvePoint="false"/>
 <arcpath id="004" x="6708.0" y="2206.0" curvePoint="false"/>
 <arcpath id="005" x="6708.0" y="2152.0" curvePoint="false"/>
 <arcpath id="006" x="6565.0" y="2056.0" curvePoint="false"/>
 <arcpath id="007" x="6565.0" y="2002.0" curvePoint="false"/>
 <arcpath id="008" x="6105.0" y="1906.0" curvePoint="false"/>
 <arcpath id="009" x="6105.0" y="1852.0" curvePoint="false"/>
 <arcpath id="010" x="5203.0" y="1756.0" curvePoint="false"/>
 <arcpath id="011" x="5203.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Back.DefMarking to Back.AttackerShakesOffMarker" source="Back.DefMarking" target="Back.AttackerShakesOffMarker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7463.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="7457.0" y="1606.0" curvePoint="false"/>
 <arcpath id="002" x="5200.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="5203.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Back.AttackerShakesOffMarker to Back.DefNoBall" source="Back.AttackerShakesOffMarker" target="Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5203.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="5203.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="6105.0" y="1852.0" curvePoint="false"/>
 <arcpath id="003" x="6105.0" y="1906.0" curvePoint="false"/>
 <arcpath id="004" x="6565.0" y="2002.0" curvePoint="false"/>
 <arcpath id="005" x="6565.0" y="2056.0" curvePoint="false"/>
 <arcpath id="006" x="6708.0" y="2152.0" curvePoint="false"/>
 <arcpath id="007" x="6708.0" y="2206.0" curvePoint="false"/>
 <arcpath id="008" x="6625.0" y="2302.0" curvePoint="false"/>
 <arcpath id="009" x="6625.0" y="2356.0" curvePoint="false"/>
 <arcpath id="010" x="6763.0" y="2452.0" curvePoint="false"/>
 <arcpath id="011" x="6763.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Back.AttackerShakesOffMarker to NOT_Back.DefMarking" source="Back.AttackerShakesOffMarker" target="NOT_Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5203.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="5206.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="7616.0" y="1606.0" curvePoint="false"/>
 <arcpath id="003" x="7616.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to Back.MarkingEndsWithTheAttack" source="NOT_BallInPenaltyArea" target="Back.MarkingEndsWithTheAttack"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8190.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8188.285714285715" y="1606.0" curvePoint="false"/>
 <arcpath id="002" x="7589.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="7583.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Back.DefMarking to Back.MarkingEndsWithTheAttack" source="Back.DefMarking" target="Back.MarkingEndsWithTheAttack"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7463.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="7469.0" y="1606.0" curvePoint="false"/>
 <arcpath id="002" x="7577.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="7583.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Back.MarkingEndsWithTheAttack to NOT_BallInPenaltyArea" source="Back.MarkingEndsWithTheAttack" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7583.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="7589.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="8188.285714285715" y="1606.0" curvePoint="false"/>
 <arcpath id="003" x="8190.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="Back.MarkingEndsWithTheAttack to NOT_Back.DefMarking" source="Back.MarkingEndsWithTheAttack" target="NOT_Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7583.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="7583.0" y="1702.0" curvePoint="false"/>
 <arcpath id="002" x="7622.0" y="1606.0" curvePoint="false"/>
 <arcpath id="003" x="7616.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefNoBall to Back.PassCollected" source="NOT_Back.DefNoBall" target="Back.PassCollected"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6909.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6915.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="9505.4" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="9503.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Back.PassCollected" source="NOT_Keeper.GKHasBall" target="Back.PassCollected"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6327.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="6327.0" y="2514.0" curvePoint="false"/>
 <arcpath id="003" x="9495.8" y="2514.0" curvePoint="false"/>
 <arcpath id="004" x="9495.8" y="2602.0" curvePoint="false"/>
 <arcpath id="005" x="9503.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="Back.DefPassing to Back.PassCollected" source="Back.DefPassing" target="Back.PassCollected"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10663.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="10663.0" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="10645.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="10645.0" y="2206.0" curvePoint="false"/>
 <arcpath id="004" x="10645.0" y="2302.0" curvePoint="false"/>
 <arcpath id="005" x="10645.0" y="2356.0" curvePoint="false"/>
 <arcpath id="006" x="10645.0" y="2452.0" curvePoint="false"/>
 <arcpath id="007" x="10645.0" y="2506.0" curvePoint="false"/>
 <arcpath id="008" x="9515.0" y="2602.0" curvePoint="false"/>
 <arcpath id="009" x="9503.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="Back.PassCollected to Back.DefNoBall" source="Back.PassCollected" target="Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9503.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="9500.6" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="6769.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="6763.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Back.PassCollected to Keeper.GKHasBall" source="Back.PassCollected" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9503.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="9491.0" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="6175.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="6163.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Back.PassCollected to NOT_Back.DefPassing" source="Back.PassCollected" target="NOT_Back.DefPassing"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9503.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="9510.2" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="10545.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="10545.0" y="2452.0" curvePoint="false"/>
 <arcpath id="004" x="10545.0" y="2356.0" curvePoint="false"/>
 <arcpath id="005" x="10545.0" y="2302.0" curvePoint="false"/>
 <arcpath id="006" x="10545.0" y="2206.0" curvePoint="false"/>
 <arcpath id="007" x="10545.0" y="2152.0" curvePoint="false"/>
 <arcpath id="008" x="10816.0" y="2056.0" curvePoint="false"/>
 <arcpath id="009" x="10816.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Back.ThrowReachesDefender" source="NOT_Keeper.GKHasBall" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6313.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="7091.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="7103.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to Back.ThrowReachesDefender" source="NOT_BallMoving2Goal" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7896.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="7893.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="7115.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="7103.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Back.ThrowReachesDefender" source="NOT_Back.DefHasBall" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5976.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5973.0" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="6825.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="6825.0" y="2206.0" curvePoint="false"/>
 <arcpath id="004" x="6825.0" y="2302.0" curvePoint="false"/>
 <arcpath id="005" x="6825.0" y="2356.0" curvePoint="false"/>
 <arcpath id="006" x="7145.0" y="2452.0" curvePoint="false"/>
 <arcpath id="007" x="7145.0" y="2506.0" curvePoint="false"/>
 <arcpath id="008" x="7111.571428571428" y="2602.0" curvePoint="false"/>
 <arcpath id="009" x="7103.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="Back.DefOpen to Back.ThrowReachesDefender" source="Back.DefOpen" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6563.0" y="1125.0" curvePoint="false"/>
 <arcpath id="001" x="6560.0" y="1156.0" curvePoint="false"/>
 <arcpath id="002" x="6025.0" y="1252.0" curvePoint="false"/>
 <arcpath id="003" x="6025.0" y="1306.0" curvePoint="false"/>
 <arcpath id="004" x="5885.0" y="1402.0" curvePoint="false"/>
 <arcpath id="005" x="5885.0" y="1456.0" curvePoint="false"/>
 <arcpath id="006" x="4905.0" y="1552.0" curvePoint="false"/>
 <arcpath id="007" x="4905.0" y="1606.0" curvePoint="false"/>
 <arcpath id="008" x="5449.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="5449.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="6325.0" y="1852.0" curvePoint="false"/>
 <arcpath id="011" x="6325.0" y="1906.0" curvePoint="false"/>
 <arcpath id="012" x="6685.0" y="2002.0" curvePoint="false"/>
 <arcpath id="013" x="6685.0" y="2056.0" curvePoint="false"/>
 <arcpath id="014" x="6745.0" y="2152.0" curvePoint="false"/>
 <arcpath id="015" x="6745.0" y="2206.0" curvePoint="false"/>
 <arcpath id="016" x="6745.0" y="2302.0" curvePoint="false"/>
 <arcpath id="017" x="6745.0" y="2356.0" curvePoint="false"/>
 <arcpath id="018" x="7085.0" y="2452.0" curvePoint="false"/>
 <arcpath id="019" x="7085.0" y="2506.0" curvePoint="false"/>
 <arcpath id="020" x="7104.714285714285" y="2602.0" curvePoint="false"/>
 <arcpath id="021" x="7103.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="Back.DefNoBall to Back.ThrowReachesDefender" source="Back.DefNoBall" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6763.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6763.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="7094.428571428572" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="7103.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="Back.ThrowReachesDefender to NOT_Keeper.GKHasBall" source="Back.ThrowReachesDefender" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7103.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="7091.0" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="6313.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Back.ThrowReachesDefender to NOT_BallMoving2Goal" source="Back.ThrowReachesDefender" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7103.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="7115.0" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="7893.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="7896.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Back.ThrowReachesDefender to Back.DefHasBall" source="Back.ThrowReachesDefender" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7103.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="7108.142857142857" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="7105.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="7105.0" y="2452.0" curvePoint="false"/>
 <arcpath id="004" x="6785.0" y="2356.0" curvePoint="false"/>
 <arcpath id="005" x="6785.0" y="2302.0" curvePoint="false"/>
 <arcpath id="006" x="6785.0" y="2206.0" curvePoint="false"/>
 <arcpath id="007" x="6785.0" y="2152.0" curvePoint="false"/>
 <arcpath id="008" x="5829.0" y="2056.0" curvePoint="false"/>
 <arcpath id="009" x="5823.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Back.ThrowReachesDefender to NOT_Back.DefOpen" source="Back.ThrowReachesDefender" target="NOT_Back.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7103.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="7101.285714285715" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="7075.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="7075.0" y="2452.0" curvePoint="false"/>
 <arcpath id="004" x="6705.0" y="2356.0" curvePoint="false"/>
 <arcpath id="005" x="6705.0" y="2302.0" curvePoint="false"/>
 <arcpath id="006" x="6728.0" y="2206.0" curvePoint="false"/>
 <arcpath id="007" x="6728.0" y="2152.0" curvePoint="false"/>
 <arcpath id="008" x="6645.0" y="2056.0" curvePoint="false"/>
 <arcpath id="009" x="6645.0" y="2002.0" curvePoint="false"/>
 <arcpath id="010" x="6285.0" y="1906.0" curvePoint="false"/>
 <arcpath id="011" x="6285.0" y="1852.0" curvePoint="false"/>
 <arcpath id="012" x="5439.0" y="1756.0" curvePoint="false"/>
 <arcpath id="013" x="5439.0" y="1702.0" curvePoint="false"/>
 <arcpath id="014" x="4845.0" y="1606.0" curvePoint="false"/>
 <arcpath id="015" x="4845.0" y="1552.0" curvePoint="false"/>
 <arcpath id="016" x="5825.0" y="1456.0" curvePoint="false"/>
 <arcpath id="017" x="5825.0" y="1402.0" curvePoint="false"/>
 <arcpath id="018" x="5965.0" y="1306.0" curvePoint="false"/>
 <arcpath id="019" x="5965.0" y="1252.0" curvePoint="false"/>
 <arcpath id="020" x="6692.0" y="1156.0" curvePoint="false"/>
 <arcpath id="021" x="6695.0" y="1125.0" curvePoint="false"/>
</arc>
<arc id="Back.ThrowReachesDefender to NOT_Back.DefNoBall" source="Back.ThrowReachesDefender" target="NOT_Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7103.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="7097.857142857143" y="2602.0" curvePoint="false"/>
 <arcpath id="002" x="6909.0" y="2506.0" curvePoint="false"/>
 <arcpath id="003" x="6909.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Back.ChanceToReceiveGone" source="NOT_Keeper.GKHasBall" target="Back.ChanceToReceiveGone"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6314.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="8185.0" y="2356.0" curvePoint="false"/>
 <arcpath id="003" x="8185.0" y="2302.0" curvePoint="false"/>
 <arcpath id="004" x="8296.0" y="2206.0" curvePoint="false"/>
 <arcpath id="005" x="8296.0" y="2152.0" curvePoint="false"/>
 <arcpath id="006" x="8411.0" y="2056.0" curvePoint="false"/>
 <arcpath id="007" x="8411.0" y="2002.0" curvePoint="false"/>
 <arcpath id="008" x="8785.0" y="1906.0" curvePoint="false"/>
 <arcpath id="009" x="8785.0" y="1852.0" curvePoint="false"/>
 <arcpath id="010" x="8785.0" y="1756.0" curvePoint="false"/>
 <arcpath id="011" x="8785.0" y="1702.0" curvePoint="false"/>
 <arcpath id="012" x="9185.0" y="1606.0" curvePoint="false"/>
 <arcpath id="013" x="9185.0" y="1552.0" curvePoint="false"/>
 <arcpath id="014" x="9185.0" y="1456.0" curvePoint="false"/>
 <arcpath id="015" x="9185.0" y="1402.0" curvePoint="false"/>
 <arcpath id="016" x="9203.0" y="1306.0" curvePoint="false"/>
 <arcpath id="017" x="9203.0" y="1275.0" curvePoint="false"/>
</arc>
<arc id="Back.DefOpen to Back.ChanceToReceiveGone" source="Back.DefOpen" target="Back.ChanceToReceiveGone"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6563.0" y="1125.0" curvePoint="false"/>
 <arcpath id="001" x="6566.0" y="1156.0" curvePoint="false"/>
 <arcpath id="002" x="9200.0" y="1252.0" curvePoint="false"/>
 <arcpath id="003" x="9203.0" y="1275.0" curvePoint="false"/>
</arc>
<arc id="Back.ChanceToReceiveGone to NOT_Keeper.GKHasBall" source="Back.ChanceToReceiveGone" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9203.0" y="1275.0" curvePoint="false"/>
 <arcpath id="001" x="9203.0" y="1306.0" curvePoint="false"/>
 <arcpath id="002" x="9185.0" y="1402.0" curvePoint="false"/>
 <arcpath id="003" x="9185.0" y="1456.0" curvePoint="false"/>
 <arcpath id="004" x="9185.0" y="1552.0" curvePoint="false"/>
 <arcpath id="005" x="9185.0" y="1606.0" curvePoint="false"/>
 <arcpath id="006" x="8785.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="8785.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="8785.0" y="1852.0" curvePoint="false"/>
 <arcpath id="009" x="8785.0" y="1906.0" curvePoint="false"/>
 <arcpath id="010" x="8411.0" y="2002.0" curvePoint="false"/>
 <arcpath id="011" x="8411.0" y="2056.0" curvePoint="false"/>
 <arcpath id="012" x="8296.0" y="2152.0" curvePoint="false"/>
 <arcpath id="013" x="8296.0" y="2206.0" curvePoint="false"/>
 <arcpath id="014" x="8185.0" y="2302.0" curvePoint="false"/>
 <arcpath id="015" x="8185.0" y="2356.0" curvePoint="false"/>
 <arcpath id="016" x="6314.0" y="2452.0" curvePoint="false"/>
 <arcpath id="017" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Back.ChanceToReceiveGone to NOT_Back.DefOpen" source="Back.ChanceToReceiveGone" target="NOT_Back.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9203.0" y="1275.0" curvePoint="false"/>
 <arcpath id="001" x="9206.0" y="1252.0" curvePoint="false"/>
 <arcpath id="002" x="6698.0" y="1156.0" curvePoint="false"/>
 <arcpath id="003" x="6695.0" y="1125.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefNoBall to Back.DefenderDispossessed" source="NOT_Back.DefNoBall" target="Back.DefenderDispossessed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6909.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6906.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="6465.0" y="2356.0" curvePoint="false"/>
 <arcpath id="003" x="6465.0" y="2302.0" curvePoint="false"/>
 <arcpath id="004" x="6500.0" y="2206.0" curvePoint="false"/>
 <arcpath id="005" x="6503.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.DefenderDispossessed" source="Back.DefHasBall" target="Back.DefenderDispossessed"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5823.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5823.0" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="6500.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="6503.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderDispossessed to Back.DefNoBall" source="Back.DefenderDispossessed" target="Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6503.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="6506.0" y="2206.0" curvePoint="false"/>
 <arcpath id="002" x="6505.0" y="2302.0" curvePoint="false"/>
 <arcpath id="003" x="6505.0" y="2356.0" curvePoint="false"/>
 <arcpath id="004" x="6757.0" y="2452.0" curvePoint="false"/>
 <arcpath id="005" x="6763.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderDispossessed to NOT_Back.DefHasBall" source="Back.DefenderDispossessed" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6503.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="6506.0" y="2152.0" curvePoint="false"/>
 <arcpath id="002" x="5970.0" y="2056.0" curvePoint="false"/>
 <arcpath id="003" x="5976.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CloseTheShotAngle to Keeper.CloseTheShotAngle.GKClose2Ball" source="action.Keeper.CloseTheShotAngle" target="Keeper.CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26973.0" y="3675.0" curvePoint="false"/>
 <arcpath id="001" x="26967.0" y="3706.0" curvePoint="false"/>
 <arcpath id="002" x="17102.0" y="3802.0" curvePoint="false"/>
 <arcpath id="003" x="17102.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.CloseTheShotAngle.GKClose2Ball" source="Keeper.GKSeeBall" target="Keeper.CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9103.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="9103.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="17108.0" y="3856.0" curvePoint="false"/>
 <arcpath id="003" x="17102.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.CloseTheShotAngle.GKClose2Ball" source="NOT_Keeper.GKClose2Ball" target="Keeper.CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6848.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6848.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="6848.0" y="3920.0" curvePoint="false"/>
 <arcpath id="003" x="17102.0" y="3920.0" curvePoint="false"/>
 <arcpath id="004" x="17102.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="17102.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CloseTheShotAngle.GKClose2Ball to action.Keeper.CloseTheShotAngle" source="Keeper.CloseTheShotAngle.GKClose2Ball" target="action.Keeper.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17102.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="17102.0" y="3802.0" curvePoint="false"/>
 <arcpath id="002" x="26967.0" y="3706.0" curvePoint="false"/>
 <arcpath id="003" x="26973.0" y="3675.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CloseTheShotAngle.GKClose2Ball to Keeper.GKSeeBall" source="Keeper.CloseTheShotAngle.GKClose2Ball" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17102.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="17108.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="9103.0" y="3952.0" curvePoint="false"/>
 <arcpath id="003" x="9103.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CloseTheShotAngle.GKClose2Ball to Keeper.GKClose2Ball" source="Keeper.CloseTheShotAngle.GKClose2Ball" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17102.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="17096.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="17096.0" y="3916.0" curvePoint="false"/>
 <arcpath id="003" x="6661.0" y="3916.0" curvePoint="false"/>
 <arcpath id="004" x="6661.0" y="3952.0" curvePoint="false"/>
 <arcpath id="005" x="6667.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CloseTheShotAngle to Keeper.CloseTheShotAngle.BallStopped" source="action.Keeper.CloseTheShotAngle" target="Keeper.CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26973.0" y="3675.0" curvePoint="false"/>
 <arcpath id="001" x="26973.0" y="3706.0" curvePoint="false"/>
 <arcpath id="002" x="19313.0" y="3802.0" curvePoint="false"/>
 <arcpath id="003" x="19313.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.CloseTheShotAngle.BallStopped" source="Keeper.GKSeeBall" target="Keeper.CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9103.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="9112.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="19307.0" y="3856.0" curvePoint="false"/>
 <arcpath id="003" x="19313.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to Keeper.CloseTheShotAngle.BallStopped" source="NOT_BallStopped" target="Keeper.CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12128.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="12140.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="12140.0" y="3928.0" curvePoint="false"/>
 <arcpath id="003" x="19319.0" y="3928.0" curvePoint="false"/>
 <arcpath id="004" x="19319.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="19313.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CloseTheShotAngle.BallStopped to action.Keeper.CloseTheShotAngle" source="Keeper.CloseTheShotAngle.BallStopped" target="action.Keeper.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19313.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="19313.0" y="3802.0" curvePoint="false"/>
 <arcpath id="002" x="26973.0" y="3706.0" curvePoint="false"/>
 <arcpath id="003" x="26973.0" y="3675.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CloseTheShotAngle.BallStopped to Keeper.GKSeeBall" source="Keeper.CloseTheShotAngle.BallStopped" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19313.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="19307.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="9112.0" y="3952.0" curvePoint="false"/>
 <arcpath id="003" x="9103.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CloseTheShotAngle.BallStopped to BallStopped" source="Keeper.CloseTheShotAngle.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19313.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="19313.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="19313.0" y="3924.0" curvePoint="false"/>
 <arcpath id="003" x="12012.0" y="3924.0" curvePoint="false"/>
 <arcpath id="004" x="12012.0" y="3952.0" curvePoint="false"/>
 <arcpath id="005" x="12003.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.KickBall to Keeper.KickBall.NOT_GKHasBall" source="action.Keeper.KickBall" target="Keeper.KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25593.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="25587.0" y="4156.0" curvePoint="false"/>
 <arcpath id="002" x="16509.0" y="4252.0" curvePoint="false"/>
 <arcpath id="003" x="16500.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.KickBall.NOT_GKHasBall" source="Keeper.GKSeeBall" target="Keeper.KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9103.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="9097.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="7619.0" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="7619.0" y="4156.0" curvePoint="false"/>
 <arcpath id="004" x="7619.0" y="4172.0" curvePoint="false"/>
 <arcpath id="005" x="16497.0" y="4172.0" curvePoint="false"/>
 <arcpath id="006" x="16497.0" y="4252.0" curvePoint="false"/>
 <arcpath id="007" x="16500.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Keeper.KickBall.NOT_GKHasBall" source="Keeper.GKHasBall" target="Keeper.KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6163.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6168.142857142857" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="8865.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="8865.0" y="2656.0" curvePoint="false"/>
 <arcpath id="004" x="8865.0" y="2752.0" curvePoint="false"/>
 <arcpath id="005" x="8865.0" y="2806.0" curvePoint="false"/>
 <arcpath id="006" x="8865.0" y="2902.0" curvePoint="false"/>
 <arcpath id="007" x="8865.0" y="2956.0" curvePoint="false"/>
 <arcpath id="008" x="8865.0" y="3052.0" curvePoint="false"/>
 <arcpath id="009" x="8865.0" y="3106.0" curvePoint="false"/>
 <arcpath id="010" x="8865.0" y="3202.0" curvePoint="false"/>
 <arcpath id="011" x="8865.0" y="3256.0" curvePoint="false"/>
 <arcpath id="012" x="8865.0" y="3352.0" curvePoint="false"/>
 <arcpath id="013" x="8865.0" y="3406.0" curvePoint="false"/>
 <arcpath id="014" x="8865.0" y="3502.0" curvePoint="false"/>
 <arcpath id="015" x="8865.0" y="3556.0" curvePoint="false"/>
 <arcpath id="016" x="8865.0" y="3652.0" curvePoint="false"/>
 <arcpath id="017" x="8865.0" y="3706.0" curvePoint="false"/>
 <arcpath id="018" x="8865.0" y="3802.0" curvePoint="false"/>
 <arcpath id="019" x="8865.0" y="3856.0" curvePoint="false"/>
 <arcpath id="020" x="8865.0" y="3952.0" curvePoint="false"/>
 <arcpath id="021" x="8865.0" y="4006.0" curvePoint="false"/>
 <arcpath id="022" x="7609.0" y="4102.0" curvePoint="false"/>
 <arcpath id="023" x="7609.0" y="4156.0" curvePoint="false"/>
 <arcpath id="024" x="7609.0" y="4168.0" curvePoint="false"/>
 <arcpath id="025" x="16491.0" y="4168.0" curvePoint="false"/>
 <arcpath id="026" x="16491.0" y="4252.0" curvePoint="false"/>
 <arcpath id="027" x="16500.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.KickBall.NOT_GKHasBall to action.Keeper.KickBall" source="Keeper.KickBall.NOT_GKHasBall" target="action.Keeper.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16500.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="16509.0" y="4252.0" curvePoint="false"/>
 <arcpath id="002" x="25587.0" y="4156.0" curvePoint="false"/>
 <arcpath id="003" x="25593.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.KickBall.NOT_GKHasBall to Keeper.GKSeeBall" source="Keeper.KickBall.NOT_GKHasBall" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16500.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="16497.0" y="4252.0" curvePoint="false"/>
 <arcpath id="002" x="16497.0" y="4172.0" curvePoint="false"/>
 <arcpath id="003" x="7619.0" y="4172.0" curvePoint="false"/>
 <arcpath id="004" x="7619.0" y="4156.0" curvePoint="false"/>
 <arcpath id="005" x="7619.0" y="4102.0" curvePoint="false"/>
 <arcpath id="006" x="9097.0" y="4006.0" curvePoint="false"/>
 <arcpath id="007" x="9103.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.KickBall.NOT_GKHasBall to NOT_Keeper.GKHasBall" source="Keeper.KickBall.NOT_GKHasBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16500.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="16503.0" y="4252.0" curvePoint="false"/>
 <arcpath id="002" x="16503.0" y="4176.0" curvePoint="false"/>
 <arcpath id="003" x="7629.0" y="4176.0" curvePoint="false"/>
 <arcpath id="004" x="7629.0" y="4156.0" curvePoint="false"/>
 <arcpath id="005" x="7629.0" y="4102.0" curvePoint="false"/>
 <arcpath id="006" x="8925.0" y="4006.0" curvePoint="false"/>
 <arcpath id="007" x="8925.0" y="3952.0" curvePoint="false"/>
 <arcpath id="008" x="8925.0" y="3856.0" curvePoint="false"/>
 <arcpath id="009" x="8925.0" y="3802.0" curvePoint="false"/>
 <arcpath id="010" x="8925.0" y="3706.0" curvePoint="false"/>
 <arcpath id="011" x="8925.0" y="3652.0" curvePoint="false"/>
 <arcpath id="012" x="8925.0" y="3556.0" curvePoint="false"/>
 <arcpath id="013" x="8925.0" y="3502.0" curvePoint="false"/>
 <arcpath id="014" x="8925.0" y="3406.0" curvePoint="false"/>
 <arcpath id="015" x="8925.0" y="3352.0" curvePoint="false"/>
 <arcpath id="016" x="8925.0" y="3256.0" curvePoint="false"/>
 <arcpath id="017" x="8925.0" y="3202.0" curvePoint="false"/>
 <arcpath id="018" x="8925.0" y="3106.0" curvePoint="false"/>
 <arcpath id="019" x="8925.0" y="3052.0" curvePoint="false"/>
 <arcpath id="020" x="8925.0" y="2956.0" curvePoint="false"/>
 <arcpath id="021" x="8925.0" y="2902.0" curvePoint="false"/>
 <arcpath id="022" x="8925.0" y="2806.0" curvePoint="false"/>
 <arcpath id="023" x="8925.0" y="2752.0" curvePoint="false"/>
 <arcpath id="024" x="8925.0" y="2656.0" curvePoint="false"/>
 <arcpath id="025" x="8925.0" y="2602.0" curvePoint="false"/>
 <arcpath id="026" x="6319.0" y="2506.0" curvePoint="false"/>
 <arcpath id="027" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CatchBall to Keeper.CatchBall.GKHasBall" source="action.Keeper.CatchBall" target="Keeper.CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26398.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="26386.0" y="4156.0" curvePoint="false"/>
 <arcpath id="002" x="16763.0" y="4252.0" curvePoint="false"/>
 <arcpath id="003" x="16751.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.CatchBall.GKHasBall" source="Keeper.GKSeeBall" target="Keeper.CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9103.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="9103.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="7669.0" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="7669.0" y="4156.0" curvePoint="false"/>
 <arcpath id="004" x="7669.0" y="4192.0" curvePoint="false"/>
 <arcpath id="005" x="16753.4" y="4192.0" curvePoint="false"/>
 <arcpath id="006" x="16753.4" y="4252.0" curvePoint="false"/>
 <arcpath id="007" x="16751.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.CatchBall.GKHasBall" source="Keeper.GKClose2Ball" target="Keeper.CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6667.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6672.142857142857" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="7659.0" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="7659.0" y="4156.0" curvePoint="false"/>
 <arcpath id="004" x="7659.0" y="4188.0" curvePoint="false"/>
 <arcpath id="005" x="16748.6" y="4188.0" curvePoint="false"/>
 <arcpath id="006" x="16748.6" y="4252.0" curvePoint="false"/>
 <arcpath id="007" x="16751.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Keeper.CatchBall.GKHasBall" source="NOT_Back.DefHasBall" target="Keeper.CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5976.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5985.0" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="10005.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="10005.0" y="2206.0" curvePoint="false"/>
 <arcpath id="004" x="10005.0" y="2302.0" curvePoint="false"/>
 <arcpath id="005" x="10005.0" y="2356.0" curvePoint="false"/>
 <arcpath id="006" x="10005.0" y="2452.0" curvePoint="false"/>
 <arcpath id="007" x="10005.0" y="2506.0" curvePoint="false"/>
 <arcpath id="008" x="8965.0" y="2602.0" curvePoint="false"/>
 <arcpath id="009" x="8965.0" y="2656.0" curvePoint="false"/>
 <arcpath id="010" x="8965.0" y="2752.0" curvePoint="false"/>
 <arcpath id="011" x="8965.0" y="2806.0" curvePoint="false"/>
 <arcpath id="012" x="8965.0" y="2902.0" curvePoint="false"/>
 <arcpath id="013" x="8965.0" y="2956.0" curvePoint="false"/>
 <arcpath id="014" x="8965.0" y="3052.0" curvePoint="false"/>
 <arcpath id="015" x="8965.0" y="3106.0" curvePoint="false"/>
 <arcpath id="016" x="8965.0" y="3202.0" curvePoint="false"/>
 <arcpath id="017" x="8965.0" y="3256.0" curvePoint="false"/>
 <arcpath id="018" x="8965.0" y="3352.0" curvePoint="false"/>
 <arcpath id="019" x="8965.0" y="3406.0" curvePoint="false"/>
 <arcpath id="020" x="8965.0" y="3502.0" curvePoint="false"/>
 <arcpath id="021" x="8965.0" y="3556.0" curvePoint="false"/>
 <arcpath id="022" x="8965.0" y="3652.0" curvePoint="false"/>
 <arcpath id="023" x="8965.0" y="3706.0" curvePoint="false"/>
 <arcpath id="024" x="8965.0" y="3802.0" curvePoint="false"/>
 <arcpath id="025" x="8965.0" y="3856.0" curvePoint="false"/>
 <arcpath id="026" x="8965.0" y="3952.0" curvePoint="false"/>
 <arcpath id="027" x="8965.0" y="4006.0" curvePoint="false"/>
 <arcpath id="028" x="7639.0" y="4102.0" curvePoint="false"/>
 <arcpath id="029" x="7639.0" y="4156.0" curvePoint="false"/>
 <arcpath id="030" x="7639.0" y="4180.0" curvePoint="false"/>
 <arcpath id="031" x="16739.0" y="4180.0" curvePoint="false"/>
 <arcpath id="032" x="16739.0" y="4252.0" curvePoint="false"/>
 <arcpath id="033" x="16751.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.CatchBall.GKHasBall" source="NOT_Keeper.GKHasBall" target="Keeper.CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6321.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="9125.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="9125.0" y="2656.0" curvePoint="false"/>
 <arcpath id="004" x="9165.0" y="2752.0" curvePoint="false"/>
 <arcpath id="005" x="9165.0" y="2806.0" curvePoint="false"/>
 <arcpath id="006" x="9165.0" y="2902.0" curvePoint="false"/>
 <arcpath id="007" x="9165.0" y="2956.0" curvePoint="false"/>
 <arcpath id="008" x="9165.0" y="3052.0" curvePoint="false"/>
 <arcpath id="009" x="9165.0" y="3106.0" curvePoint="false"/>
 <arcpath id="010" x="9165.0" y="3202.0" curvePoint="false"/>
 <arcpath id="011" x="9165.0" y="3256.0" curvePoint="false"/>
 <arcpath id="012" x="9165.0" y="3352.0" curvePoint="false"/>
 <arcpath id="013" x="9165.0" y="3406.0" curvePoint="false"/>
 <arcpath id="014" x="9165.0" y="3502.0" curvePoint="false"/>
 <arcpath id="015" x="9165.0" y="3556.0" curvePoint="false"/>
 <arcpath id="016" x="9165.0" y="3652.0" curvePoint="false"/>
 <arcpath id="017" x="9165.0" y="3706.0" curvePoint="false"/>
 <arcpath id="018" x="9165.0" y="3802.0" curvePoint="false"/>
 <arcpath id="019" x="9165.0" y="3856.0" curvePoint="false"/>
 <arcpath id="020" x="9433.0" y="3952.0" curvePoint="false"/>
 <arcpath id="021" x="9433.0" y="4006.0" curvePoint="false"/>
 <arcpath id="022" x="7679.0" y="4102.0" curvePoint="false"/>
 <arcpath id="023" x="7679.0" y="4156.0" curvePoint="false"/>
 <arcpath id="024" x="7679.0" y="4196.0" curvePoint="false"/>
 <arcpath id="025" x="16758.2" y="4196.0" curvePoint="false"/>
 <arcpath id="026" x="16758.2" y="4252.0" curvePoint="false"/>
 <arcpath id="027" x="16751.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CatchBall.GKHasBall to action.Keeper.CatchBall" source="Keeper.CatchBall.GKHasBall" target="action.Keeper.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16751.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="16763.0" y="4252.0" curvePoint="false"/>
 <arcpath id="002" x="26386.0" y="4156.0" curvePoint="false"/>
 <arcpath id="003" x="26398.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CatchBall.GKHasBall to Keeper.GKSeeBall" source="Keeper.CatchBall.GKHasBall" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16751.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="16753.4" y="4252.0" curvePoint="false"/>
 <arcpath id="002" x="16753.4" y="4192.0" curvePoint="false"/>
 <arcpath id="003" x="7669.0" y="4192.0" curvePoint="false"/>
 <arcpath id="004" x="7669.0" y="4156.0" curvePoint="false"/>
 <arcpath id="005" x="7669.0" y="4102.0" curvePoint="false"/>
 <arcpath id="006" x="9103.0" y="4006.0" curvePoint="false"/>
 <arcpath id="007" x="9103.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CatchBall.GKHasBall to Keeper.GKClose2Ball" source="Keeper.CatchBall.GKHasBall" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16751.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="16748.6" y="4252.0" curvePoint="false"/>
 <arcpath id="002" x="16748.6" y="4188.0" curvePoint="false"/>
 <arcpath id="003" x="7659.0" y="4188.0" curvePoint="false"/>
 <arcpath id="004" x="7659.0" y="4156.0" curvePoint="false"/>
 <arcpath id="005" x="7659.0" y="4102.0" curvePoint="false"/>
 <arcpath id="006" x="6672.142857142857" y="4006.0" curvePoint="false"/>
 <arcpath id="007" x="6667.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CatchBall.GKHasBall to NOT_Back.DefHasBall" source="Keeper.CatchBall.GKHasBall" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16751.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="16739.0" y="4252.0" curvePoint="false"/>
 <arcpath id="002" x="16739.0" y="4180.0" curvePoint="false"/>
 <arcpath id="003" x="7639.0" y="4180.0" curvePoint="false"/>
 <arcpath id="004" x="7639.0" y="4156.0" curvePoint="false"/>
 <arcpath id="005" x="7639.0" y="4102.0" curvePoint="false"/>
 <arcpath id="006" x="8965.0" y="4006.0" curvePoint="false"/>
 <arcpath id="007" x="8965.0" y="3952.0" curvePoint="false"/>
 <arcpath id="008" x="8965.0" y="3856.0" curvePoint="false"/>
 <arcpath id="009" x="8965.0" y="3802.0" curvePoint="false"/>
 <arcpath id="010" x="8965.0" y="3706.0" curvePoint="false"/>
 <arcpath id="011" x="8965.0" y="3652.0" curvePoint="false"/>
 <arcpath id="012" x="8965.0" y="3556.0" curvePoint="false"/>
 <arcpath id="013" x="8965.0" y="3502.0" curvePoint="false"/>
 <arcpath id="014" x="8965.0" y="3406.0" curvePoint="false"/>
 <arcpath id="015" x="8965.0" y="3352.0" curvePoint="false"/>
 <arcpath id="016" x="8965.0" y="3256.0" curvePoint="false"/>
 <arcpath id="017" x="8965.0" y="3202.0" curvePoint="false"/>
 <arcpath id="018" x="8965.0" y="3106.0" curvePoint="false"/>
 <arcpath id="019" x="8965.0" y="3052.0" curvePoint="false"/>
 <arcpath id="020" x="8965.0" y="2956.0" curvePoint="false"/>
 <arcpath id="021" x="8965.0" y="2902.0" curvePoint="false"/>
 <arcpath id="022" x="8965.0" y="2806.0" curvePoint="false"/>
 <arcpath id="023" x="8965.0" y="2752.0" curvePoint="false"/>
 <arcpath id="024" x="8965.0" y="2656.0" curvePoint="false"/>
 <arcpath id="025" x="8965.0" y="2602.0" curvePoint="false"/>
 <arcpath id="026" x="10005.0" y="2506.0" curvePoint="false"/>
 <arcpath id="027" x="10005.0" y="2452.0" curvePoint="false"/>
 <arcpath id="028" x="10005.0" y="2356.0" curvePoint="false"/>
 <arcpath id="029" x="10005.0" y="2302.0" curvePoint="false"/>
 <arcpath id="030" x="10005.0" y="2206.0" curvePoint="false"/>
 <arcpath id="031" x="10005.0" y="2152.0" curvePoint="false"/>
 <arcpath id="032" x="5985.0" y="2056.0" curvePoint="false"/>
 <arcpath id="033" x="5976.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CatchBall.GKHasBall to Keeper.GKHasBall" source="Keeper.CatchBall.GKHasBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16751.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="16743.8" y="4252.0" curvePoint="false"/>
 <arcpath id="002" x="16743.8" y="4184.0" curvePoint="false"/>
 <arcpath id="003" x="7649.0" y="4184.0" curvePoint="false"/>
 <arcpath id="004" x="7649.0" y="4156.0" curvePoint="false"/>
 <arcpath id="005" x="7649.0" y="4102.0" curvePoint="false"/>
 <arcpath id="006" x="9005.0" y="4006.0" curvePoint="false"/>
 <arcpath id="007" x="9005.0" y="3952.0" curvePoint="false"/>
 <arcpath id="008" x="9005.0" y="3856.0" curvePoint="false"/>
 <arcpath id="009" x="9005.0" y="3802.0" curvePoint="false"/>
 <arcpath id="010" x="9005.0" y="3706.0" curvePoint="false"/>
 <arcpath id="011" x="9005.0" y="3652.0" curvePoint="false"/>
 <arcpath id="012" x="9005.0" y="3556.0" curvePoint="false"/>
 <arcpath id="013" x="9005.0" y="3502.0" curvePoint="false"/>
 <arcpath id="014" x="9005.0" y="3406.0" curvePoint="false"/>
 <arcpath id="015" x="9005.0" y="3352.0" curvePoint="false"/>
 <arcpath id="016" x="9005.0" y="3256.0" curvePoint="false"/>
 <arcpath id="017" x="9005.0" y="3202.0" curvePoint="false"/>
 <arcpath id="018" x="9005.0" y="3106.0" curvePoint="false"/>
 <arcpath id="019" x="9005.0" y="3052.0" curvePoint="false"/>
 <arcpath id="020" x="9005.0" y="2956.0" curvePoint="false"/>
 <arcpath id="021" x="9005.0" y="2902.0" curvePoint="false"/>
 <arcpath id="022" x="9005.0" y="2806.0" curvePoint="false"/>
 <arcpath id="023" x="9005.0" y="2752.0" curvePoint="false"/>
 <arcpath id="024" x="9005.0" y="2656.0" curvePoint="false"/>
 <arcpath id="025" x="9005.0" y="2602.0" curvePoint="false"/>
 <arcpath id="026" x="6171.571428571428" y="2506.0" curvePoint="false"/>
 <arcpath id="027" x="6163.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" source="action.Keeper.DefendOnGoalLine" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25960.0" y="3675.0" curvePoint="false"/>
 <arcpath id="001" x="25952.0" y="3706.0" curvePoint="false"/>
 <arcpath id="002" x="16163.0" y="3802.0" curvePoint="false"/>
 <arcpath id="003" x="16160.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" source="Keeper.GKSeeBall" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9103.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="9097.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="16172.0" y="3856.0" curvePoint="false"/>
 <arcpath id="003" x="16160.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" source="Keeper.GKInPosition" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6723.0" y="3225.0" curvePoint="false"/>
 <arcpath id="001" x="6717.0" y="3256.0" curvePoint="false"/>
 <arcpath id="002" x="6245.0" y="3352.0" curvePoint="false"/>
 <arcpath id="003" x="6245.0" y="3406.0" curvePoint="false"/>
 <arcpath id="004" x="6245.0" y="3502.0" curvePoint="false"/>
 <arcpath id="005" x="6245.0" y="3556.0" curvePoint="false"/>
 <arcpath id="006" x="6505.0" y="3652.0" curvePoint="false"/>
 <arcpath id="007" x="6505.0" y="3706.0" curvePoint="false"/>
 <arcpath id="008" x="16157.0" y="3802.0" curvePoint="false"/>
 <arcpath id="009" x="16160.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInGoal to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" source="NOT_Keeper.GKInGoal" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6476.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6479.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="6479.0" y="3896.0" curvePoint="false"/>
 <arcpath id="003" x="16166.0" y="3896.0" curvePoint="false"/>
 <arcpath id="004" x="16166.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="16160.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInCloseGoal to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" source="Keeper.GKInCloseGoal" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5199.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="5199.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="5199.0" y="3884.0" curvePoint="false"/>
 <arcpath id="003" x="16148.0" y="3884.0" curvePoint="false"/>
 <arcpath id="004" x="16148.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="16160.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal to action.Keeper.DefendOnGoalLine" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16160.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="16163.0" y="3802.0" curvePoint="false"/>
 <arcpath id="002" x="25952.0" y="3706.0" curvePoint="false"/>
 <arcpath id="003" x="25960.0" y="3675.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal to Keeper.GKSeeBall" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16160.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="16172.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="9097.0" y="3952.0" curvePoint="false"/>
 <arcpath id="003" x="9103.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal to Keeper.GKInPosition" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16160.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="16157.0" y="3802.0" curvePoint="false"/>
 <arcpath id="002" x="6505.0" y="3706.0" curvePoint="false"/>
 <arcpath id="003" x="6505.0" y="3652.0" curvePoint="false"/>
 <arcpath id="004" x="6245.0" y="3556.0" curvePoint="false"/>
 <arcpath id="005" x="6245.0" y="3502.0" curvePoint="false"/>
 <arcpath id="006" x="6245.0" y="3406.0" curvePoint="false"/>
 <arcpath id="007" x="6245.0" y="3352.0" curvePoint="false"/>
 <arcpath id="008" x="6717.0" y="3256.0" curvePoint="false"/>
 <arcpath id="009" x="6723.0" y="3225.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal to Keeper.GKInGoal" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" target="Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16160.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="16160.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="16160.0" y="3892.0" curvePoint="false"/>
 <arcpath id="003" x="6323.0" y="3892.0" curvePoint="false"/>
 <arcpath id="004" x="6323.0" y="3952.0" curvePoint="false"/>
 <arcpath id="005" x="6323.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal to NOT_Keeper.GKInCloseGoal" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" target="NOT_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16160.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="16154.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="16154.0" y="3888.0" curvePoint="false"/>
 <arcpath id="003" x="5387.0" y="3888.0" curvePoint="false"/>
 <arcpath id="004" x="5387.0" y="3952.0" curvePoint="false"/>
 <arcpath id="005" x="5387.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" source="action.Keeper.DefendOnGoalLine" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25960.0" y="3675.0" curvePoint="false"/>
 <arcpath id="001" x="25956.0" y="3706.0" curvePoint="false"/>
 <arcpath id="002" x="16627.0" y="3802.0" curvePoint="false"/>
 <arcpath id="003" x="16624.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKSeeBall" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9103.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="9100.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="16636.0" y="3856.0" curvePoint="false"/>
 <arcpath id="003" x="16624.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKInPosition" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6723.0" y="3225.0" curvePoint="false"/>
 <arcpath id="001" x="6729.0" y="3256.0" curvePoint="false"/>
 <arcpath id="002" x="7045.0" y="3352.0" curvePoint="false"/>
 <arcpath id="003" x="7045.0" y="3406.0" curvePoint="false"/>
 <arcpath id="004" x="7045.0" y="3502.0" curvePoint="false"/>
 <arcpath id="005" x="7045.0" y="3556.0" curvePoint="false"/>
 <arcpath id="006" x="6845.0" y="3652.0" curvePoint="false"/>
 <arcpath id="007" x="6845.0" y="3706.0" curvePoint="false"/>
 <arcpath id="008" x="16621.0" y="3802.0" curvePoint="false"/>
 <arcpath id="009" x="16624.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInGoal to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" source="NOT_Keeper.GKInGoal" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6476.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6485.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="6485.0" y="3908.0" curvePoint="false"/>
 <arcpath id="003" x="16618.0" y="3908.0" curvePoint="false"/>
 <arcpath id="004" x="16618.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="16624.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPenaltyArea to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKInPenaltyArea" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7057.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="7057.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="16624.0" y="3856.0" curvePoint="false"/>
 <arcpath id="003" x="16624.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea to action.Keeper.DefendOnGoalLine" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16624.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="16627.0" y="3802.0" curvePoint="false"/>
 <arcpath id="002" x="25956.0" y="3706.0" curvePoint="false"/>
 <arcpath id="003" x="25960.0" y="3675.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea to Keeper.GKSeeBall" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16624.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="16636.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="9100.0" y="3952.0" curvePoint="false"/>
 <arcpath id="003" x="9103.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea to Keeper.GKInPosition" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16624.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="16621.0" y="3802.0" curvePoint="false"/>
 <arcpath id="002" x="6845.0" y="3706.0" curvePoint="false"/>
 <arcpath id="003" x="6845.0" y="3652.0" curvePoint="false"/>
 <arcpath id="004" x="7045.0" y="3556.0" curvePoint="false"/>
 <arcpath id="005" x="7045.0" y="3502.0" curvePoint="false"/>
 <arcpath id="006" x="7045.0" y="3406.0" curvePoint="false"/>
 <arcpath id="007" x="7045.0" y="3352.0" curvePoint="false"/>
 <arcpath id="008" x="6729.0" y="3256.0" curvePoint="false"/>
 <arcpath id="009" x="6723.0" y="3225.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea to Keeper.GKInGoal" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16624.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="16612.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="16612.0" y="3904.0" curvePoint="false"/>
 <arcpath id="003" x="6329.0" y="3904.0" curvePoint="false"/>
 <arcpath id="004" x="6329.0" y="3952.0" curvePoint="false"/>
 <arcpath id="005" x="6323.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea to NOT_Keeper.GKInPenaltyArea" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" target="NOT_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16624.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="16630.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="7259.0" y="3952.0" curvePoint="false"/>
 <arcpath id="003" x="7259.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" source="action.Keeper.DefendOnGoalLine" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25960.0" y="3675.0" curvePoint="false"/>
 <arcpath id="001" x="25948.0" y="3706.0" curvePoint="false"/>
 <arcpath id="002" x="15543.0" y="3802.0" curvePoint="false"/>
 <arcpath id="003" x="15540.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" source="Keeper.GKSeeBall" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9103.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="9094.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="15552.0" y="3856.0" curvePoint="false"/>
 <arcpath id="003" x="15540.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" source="Keeper.GKInPosition" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6723.0" y="3225.0" curvePoint="false"/>
 <arcpath id="001" x="6711.0" y="3256.0" curvePoint="false"/>
 <arcpath id="002" x="6105.0" y="3352.0" curvePoint="false"/>
 <arcpath id="003" x="6105.0" y="3406.0" curvePoint="false"/>
 <arcpath id="004" x="6045.0" y="3502.0" curvePoint="false"/>
 <arcpath id="005" x="6045.0" y="3556.0" curvePoint="false"/>
 <arcpath id="006" x="5825.0" y="3652.0" curvePoint="false"/>
 <arcpath id="007" x="5825.0" y="3706.0" curvePoint="false"/>
 <arcpath id="008" x="15537.0" y="3802.0" curvePoint="false"/>
 <arcpath id="009" x="15540.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInGoal to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" source="NOT_Keeper.GKInGoal" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6476.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6473.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="6473.0" y="3880.0" curvePoint="false"/>
 <arcpath id="003" x="15546.0" y="3880.0" curvePoint="false"/>
 <arcpath id="004" x="15546.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="15540.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInOffGoal to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" source="Keeper.GKInOffGoal" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4803.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="4803.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="4803.0" y="3868.0" curvePoint="false"/>
 <arcpath id="003" x="15528.0" y="3868.0" curvePoint="false"/>
 <arcpath id="004" x="15528.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="15540.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal to action.Keeper.DefendOnGoalLine" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15540.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="15543.0" y="3802.0" curvePoint="false"/>
 <arcpath id="002" x="25948.0" y="3706.0" curvePoint="false"/>
 <arcpath id="003" x="25960.0" y="3675.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal to Keeper.GKSeeBall" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15540.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="15552.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="9094.0" y="3952.0" curvePoint="false"/>
 <arcpath id="003" x="9103.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal to Keeper.GKInPosition" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15540.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="15537.0" y="3802.0" curvePoint="false"/>
 <arcpath id="002" x="5825.0" y="3706.0" curvePoint="false"/>
 <arcpath id="003" x="5825.0" y="3652.0" curvePoint="false"/>
 <arcpath id="004" x="6045.0" y="3556.0" curvePoint="false"/>
 <arcpath id="005" x="6045.0" y="3502.0" curvePoint="false"/>
 <arcpath id="006" x="6105.0" y="3406.0" curvePoint="false"/>
 <arcpath id="007" x="6105.0" y="3352.0" curvePoint="false"/>
 <arcpath id="008" x="6711.0" y="3256.0" curvePoint="false"/>
 <arcpath id="009" x="6723.0" y="3225.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal to Keeper.GKInGoal" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" target="Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15540.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="15540.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="15540.0" y="3876.0" curvePoint="false"/>
 <arcpath id="003" x="6317.0" y="3876.0" curvePoint="false"/>
 <arcpath id="004" x="6317.0" y="3952.0" curvePoint="false"/>
 <arcpath id="005" x="6323.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal to NOT_Keeper.GKInOffGoal" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" target="NOT_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15540.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="15534.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="15534.0" y="3872.0" curvePoint="false"/>
 <arcpath id="003" x="4977.0" y="3872.0" curvePoint="false"/>
 <arcpath id="004" x="4977.0" y="3952.0" curvePoint="false"/>
 <arcpath id="005" x="4977.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.DefendOnGoalLine.BallStopped" source="action.Keeper.DefendOnGoalLine" target="Keeper.DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25960.0" y="3675.0" curvePoint="false"/>
 <arcpath id="001" x="25960.0" y="3706.0" curvePoint="false"/>
 <arcpath id="002" x="19023.0" y="3802.0" curvePoint="false"/>
 <arcpath id="003" x="19020.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.DefendOnGoalLine.BallStopped" source="Keeper.GKSeeBall" target="Keeper.DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9103.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="9109.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="19014.0" y="3856.0" curvePoint="false"/>
 <arcpath id="003" x="19020.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.DefendOnGoalLine.BallStopped" source="Keeper.GKInPosition" target="Keeper.DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6723.0" y="3225.0" curvePoint="false"/>
 <arcpath id="001" x="6735.0" y="3256.0" curvePoint="false"/>
 <arcpath id="002" x="9365.0" y="3352.0" curvePoint="false"/>
 <arcpath id="003" x="9365.0" y="3406.0" curvePoint="false"/>
 <arcpath id="004" x="9365.0" y="3502.0" curvePoint="false"/>
 <arcpath id="005" x="9365.0" y="3556.0" curvePoint="false"/>
 <arcpath id="006" x="9365.0" y="3652.0" curvePoint="false"/>
 <arcpath id="007" x="9365.0" y="3706.0" curvePoint="false"/>
 <arcpath id="008" x="19017.0" y="3802.0" curvePoint="false"/>
 <arcpath id="009" x="19020.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to Keeper.DefendOnGoalLine.BallStopped" source="NOT_BallStopped" target="Keeper.DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12128.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="12135.2" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="19026.0" y="3856.0" curvePoint="false"/>
 <arcpath id="003" x="19020.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.BallStopped to action.Keeper.DefendOnGoalLine" source="Keeper.DefendOnGoalLine.BallStopped" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19020.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="19023.0" y="3802.0" curvePoint="false"/>
 <arcpath id="002" x="25960.0" y="3706.0" curvePoint="false"/>
 <arcpath id="003" x="25960.0" y="3675.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.BallStopped to Keeper.GKSeeBall" source="Keeper.DefendOnGoalLine.BallStopped" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19020.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="19014.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="9109.0" y="3952.0" curvePoint="false"/>
 <arcpath id="003" x="9103.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.BallStopped to Keeper.GKInPosition" source="Keeper.DefendOnGoalLine.BallStopped" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19020.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="19017.0" y="3802.0" curvePoint="false"/>
 <arcpath id="002" x="9365.0" y="3706.0" curvePoint="false"/>
 <arcpath id="003" x="9365.0" y="3652.0" curvePoint="false"/>
 <arcpath id="004" x="9365.0" y="3556.0" curvePoint="false"/>
 <arcpath id="005" x="9365.0" y="3502.0" curvePoint="false"/>
 <arcpath id="006" x="9365.0" y="3406.0" curvePoint="false"/>
 <arcpath id="007" x="9365.0" y="3352.0" curvePoint="false"/>
 <arcpath id="008" x="6735.0" y="3256.0" curvePoint="false"/>
 <arcpath id="009" x="6723.0" y="3225.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.BallStopped to BallStopped" source="Keeper.DefendOnGoalLine.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19020.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="19020.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="12006.0" y="3952.0" curvePoint="false"/>
 <arcpath id="003" x="12003.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.Go2HomePosition to Keeper.Go2HomePosition.GKInPosition" source="action.Keeper.Go2HomePosition" target="Keeper.Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26540.0" y="2925.0" curvePoint="false"/>
 <arcpath id="001" x="26531.0" y="2956.0" curvePoint="false"/>
 <arcpath id="002" x="16440.0" y="3052.0" curvePoint="false"/>
 <arcpath id="003" x="16440.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInPosition to Keeper.Go2HomePosition.GKInPosition" source="NOT_Keeper.GKInPosition" target="Keeper.Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6904.0" y="3225.0" curvePoint="false"/>
 <arcpath id="001" x="6904.0" y="3202.0" curvePoint="false"/>
 <arcpath id="002" x="16443.0" y="3106.0" curvePoint="false"/>
 <arcpath id="003" x="16440.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="Keeper.Go2HomePosition.GKInPosition to action.Keeper.Go2HomePosition" source="Keeper.Go2HomePosition.GKInPosition" target="action.Keeper.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16440.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="16440.0" y="3052.0" curvePoint="false"/>
 <arcpath id="002" x="26531.0" y="2956.0" curvePoint="false"/>
 <arcpath id="003" x="26540.0" y="2925.0" curvePoint="false"/>
</arc>
<arc id="Keeper.Go2HomePosition.GKInPosition to Keeper.GKInPosition" source="Keeper.Go2HomePosition.GKInPosition" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16440.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="16437.0" y="3106.0" curvePoint="false"/>
 <arcpath id="002" x="6714.0" y="3202.0" curvePoint="false"/>
 <arcpath id="003" x="6723.0" y="3225.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.GoTowardsTheBall to Keeper.GoTowardsTheBall.GKClose2Ball" source="action.Keeper.GoTowardsTheBall" target="Keeper.GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26878.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="26875.0" y="2656.0" curvePoint="false"/>
 <arcpath id="002" x="16940.0" y="2752.0" curvePoint="false"/>
 <arcpath id="003" x="16940.0" y="2775.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.GoTowardsTheBall.GKClose2Ball" source="Keeper.GKSeeBall" target="Keeper.GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9103.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="9106.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="18722.0" y="3856.0" curvePoint="false"/>
 <arcpath id="003" x="18722.0" y="3802.0" curvePoint="false"/>
 <arcpath id="004" x="18722.0" y="3706.0" curvePoint="false"/>
 <arcpath id="005" x="18722.0" y="3652.0" curvePoint="false"/>
 <arcpath id="006" x="18722.0" y="3556.0" curvePoint="false"/>
 <arcpath id="007" x="18722.0" y="3502.0" curvePoint="false"/>
 <arcpath id="008" x="18722.0" y="3406.0" curvePoint="false"/>
 <arcpath id="009" x="18722.0" y="3352.0" curvePoint="false"/>
 <arcpath id="010" x="18722.0" y="3256.0" curvePoint="false"/>
 <arcpath id="011" x="18722.0" y="3202.0" curvePoint="false"/>
 <arcpath id="012" x="18722.0" y="3106.0" curvePoint="false"/>
 <arcpath id="013" x="18722.0" y="3052.0" curvePoint="false"/>
 <arcpath id="014" x="18722.0" y="2956.0" curvePoint="false"/>
 <arcpath id="015" x="18722.0" y="2902.0" curvePoint="false"/>
 <arcpath id="016" x="16946.0" y="2806.0" curvePoint="false"/>
 <arcpath id="017" x="16940.0" y="2775.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.GoTowardsTheBall.GKClose2Ball" source="NOT_Keeper.GKClose2Ball" target="Keeper.GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6848.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6842.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="6842.0" y="3912.0" curvePoint="false"/>
 <arcpath id="003" x="17074.0" y="3912.0" curvePoint="false"/>
 <arcpath id="004" x="17074.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="17074.0" y="3802.0" curvePoint="false"/>
 <arcpath id="006" x="16542.0" y="3706.0" curvePoint="false"/>
 <arcpath id="007" x="16542.0" y="3652.0" curvePoint="false"/>
 <arcpath id="008" x="16722.0" y="3556.0" curvePoint="false"/>
 <arcpath id="009" x="16722.0" y="3502.0" curvePoint="false"/>
 <arcpath id="010" x="16722.0" y="3406.0" curvePoint="false"/>
 <arcpath id="011" x="16722.0" y="3352.0" curvePoint="false"/>
 <arcpath id="012" x="16722.0" y="3256.0" curvePoint="false"/>
 <arcpath id="013" x="16722.0" y="3202.0" curvePoint="false"/>
 <arcpath id="014" x="16982.0" y="3106.0" curvePoint="false"/>
 <arcpath id="015" x="16982.0" y="3052.0" curvePoint="false"/>
 <arcpath id="016" x="16582.0" y="2956.0" curvePoint="false"/>
 <arcpath id="017" x="16582.0" y="2902.0" curvePoint="false"/>
 <arcpath id="018" x="16940.0" y="2806.0" curvePoint="false"/>
 <arcpath id="019" x="16940.0" y="2775.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GoTowardsTheBall.GKClose2Ball to action.Keeper.GoTowardsTheBall" source="Keeper.GoTowardsTheBall.GKClose2Ball" target="action.Keeper.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16940.0" y="2775.0" curvePoint="false"/>
 <arcpath id="001" x="16940.0" y="2752.0" curvePoint="false"/>
 <arcpath id="002" x="26875.0" y="2656.0" curvePoint="false"/>
 <arcpath id="003" x="26878.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GoTowardsTheBall.GKClose2Ball to Keeper.GKSeeBall" source="Keeper.GoTowardsTheBall.GKClose2Ball" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16940.0" y="2775.0" curvePoint="false"/>
 <arcpath id="001" x="16946.0" y="2806.0" curvePoint="false"/>
 <arcpath id="002" x="18722.0" y="2902.0" curvePoint="false"/>
 <arcpath id="003" x="18722.0" y="2956.0" curvePoint="false"/>
 <arcpath id="004" x="18722.0" y="3052.0" curvePoint="false"/>
 <arcpath id="005" x="18722.0" y="3106.0" curvePoint="false"/>
 <arcpath id="006" x="18722.0" y="3202.0" curvePoint="false"/>
 <arcpath id="007" x="18722.0" y="3256.0" curvePoint="false"/>
 <arcpath id="008" x="18722.0" y="3352.0" curvePoint="false"/>
 <arcpath id="009" x="18722.0" y="3406.0" curvePoint="false"/>
 <arcpath id="010" x="18722.0" y="3502.0" curvePoint="false"/>
 <arcpath id="011" x="18722.0" y="3556.0" curvePoint="false"/>
 <arcpath id="012" x="18722.0" y="3652.0" curvePoint="false"/>
 <arcpath id="013" x="18722.0" y="3706.0" curvePoint="false"/>
 <arcpath id="014" x="18722.0" y="3802.0" curvePoint="false"/>
 <arcpath id="015" x="18722.0" y="3856.0" curvePoint="false"/>
 <arcpath id="016" x="9106.0" y="3952.0" curvePoint="false"/>
 <arcpath id="017" x="9103.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GoTowardsTheBall.GKClose2Ball to Keeper.GKClose2Ball" source="Keeper.GoTowardsTheBall.GKClose2Ball" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16940.0" y="2775.0" curvePoint="false"/>
 <arcpath id="001" x="16934.0" y="2806.0" curvePoint="false"/>
 <arcpath id="002" x="16022.0" y="2902.0" curvePoint="false"/>
 <arcpath id="003" x="16022.0" y="2956.0" curvePoint="false"/>
 <arcpath id="004" x="16022.0" y="3052.0" curvePoint="false"/>
 <arcpath id="005" x="16022.0" y="3106.0" curvePoint="false"/>
 <arcpath id="006" x="15982.0" y="3202.0" curvePoint="false"/>
 <arcpath id="007" x="15982.0" y="3256.0" curvePoint="false"/>
 <arcpath id="008" x="16122.0" y="3352.0" curvePoint="false"/>
 <arcpath id="009" x="16122.0" y="3406.0" curvePoint="false"/>
 <arcpath id="010" x="16122.0" y="3502.0" curvePoint="false"/>
 <arcpath id="011" x="16122.0" y="3556.0" curvePoint="false"/>
 <arcpath id="012" x="16362.0" y="3652.0" curvePoint="false"/>
 <arcpath id="013" x="16362.0" y="3706.0" curvePoint="false"/>
 <arcpath id="014" x="16596.0" y="3802.0" curvePoint="false"/>
 <arcpath id="015" x="16596.0" y="3856.0" curvePoint="false"/>
 <arcpath id="016" x="16596.0" y="3900.0" curvePoint="false"/>
 <arcpath id="017" x="6655.0" y="3900.0" curvePoint="false"/>
 <arcpath id="018" x="6655.0" y="3952.0" curvePoint="false"/>
 <arcpath id="019" x="6667.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.StopGK to Keeper.StopGK.GKStopped" source="action.Keeper.StopGK" target="Keeper.StopGK.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24073.0" y="6975.0" curvePoint="false"/>
 <arcpath id="001" x="24070.0" y="7006.0" curvePoint="false"/>
 <arcpath id="002" x="13980.0" y="7102.0" curvePoint="false"/>
 <arcpath id="003" x="13980.0" y="7125.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKStopped to Keeper.StopGK.GKStopped" source="NOT_Keeper.GKStopped" target="Keeper.StopGK.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4463.0" y="7275.0" curvePoint="false"/>
 <arcpath id="001" x="4466.0" y="7252.0" curvePoint="false"/>
 <arcpath id="002" x="4466.0" y="7164.0" curvePoint="false"/>
 <arcpath id="003" x="13983.0" y="7164.0" curvePoint="false"/>
 <arcpath id="004" x="13983.0" y="7156.0" curvePoint="false"/>
 <arcpath id="005" x="13980.0" y="7125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.StopGK.GKStopped to action.Keeper.StopGK" source="Keeper.StopGK.GKStopped" target="action.Keeper.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13980.0" y="7125.0" curvePoint="false"/>
 <arcpath id="001" x="13980.0" y="7102.0" curvePoint="false"/>
 <arcpath id="002" x="24070.0" y="7006.0" curvePoint="false"/>
 <arcpath id="003" x="24073.0" y="6975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.StopGK.GKStopped to Keeper.GKStopped" source="Keeper.StopGK.GKStopped" target="Keeper.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="13980.0" y="7125.0" curvePoint="false"/>
 <arcpath id="001" x="13977.0" y="7156.0" curvePoint="false"/>
 <arcpath id="002" x="13977.0" y="7160.0" curvePoint="false"/>
 <arcpath id="003" x="4303.0" y="7160.0" curvePoint="false"/>
 <arcpath id="004" x="4303.0" y="7252.0" curvePoint="false"/>
 <arcpath id="005" x="4303.0" y="7275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.begin to Keeper.GKTask.when.NOT_GKHasBall" source="Keeper.GKTask.begin" target="Keeper.GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25913.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="25913.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="25815.0" y="202.0" curvePoint="false"/>
 <arcpath id="003" x="25815.0" y="256.0" curvePoint="false"/>
 <arcpath id="004" x="27267.0" y="352.0" curvePoint="false"/>
 <arcpath id="005" x="27267.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.GKTask.when.NOT_GKHasBall" source="NOT_Keeper.GKHasBall" target="Keeper.GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6332.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="6332.0" y="2388.0" curvePoint="false"/>
 <arcpath id="003" x="28095.0" y="2388.0" curvePoint="false"/>
 <arcpath id="004" x="28095.0" y="2356.0" curvePoint="false"/>
 <arcpath id="005" x="28095.0" y="2302.0" curvePoint="false"/>
 <arcpath id="006" x="28095.0" y="2206.0" curvePoint="false"/>
 <arcpath id="007" x="28095.0" y="2152.0" curvePoint="false"/>
 <arcpath id="008" x="28095.0" y="2056.0" curvePoint="false"/>
 <arcpath id="009" x="28095.0" y="2002.0" curvePoint="false"/>
 <arcpath id="010" x="28675.0" y="1906.0" curvePoint="false"/>
 <arcpath id="011" x="28675.0" y="1852.0" curvePoint="false"/>
 <arcpath id="012" x="28675.0" y="1756.0" curvePoint="false"/>
 <arcpath id="013" x="28675.0" y="1702.0" curvePoint="false"/>
 <arcpath id="014" x="29135.0" y="1606.0" curvePoint="false"/>
 <arcpath id="015" x="29135.0" y="1552.0" curvePoint="false"/>
 <arcpath id="016" x="29135.0" y="1456.0" curvePoint="false"/>
 <arcpath id="017" x="29135.0" y="1402.0" curvePoint="false"/>
 <arcpath id="018" x="29135.0" y="1306.0" curvePoint="false"/>
 <arcpath id="019" x="29135.0" y="1252.0" curvePoint="false"/>
 <arcpath id="020" x="29135.0" y="1156.0" curvePoint="false"/>
 <arcpath id="021" x="29135.0" y="1102.0" curvePoint="false"/>
 <arcpath id="022" x="29595.0" y="1006.0" curvePoint="false"/>
 <arcpath id="023" x="29595.0" y="952.0" curvePoint="false"/>
 <arcpath id="024" x="29595.0" y="856.0" curvePoint="false"/>
 <arcpath id="025" x="29595.0" y="802.0" curvePoint="false"/>
 <arcpath id="026" x="29715.0" y="706.0" curvePoint="false"/>
 <arcpath id="027" x="29715.0" y="652.0" curvePoint="false"/>
 <arcpath id="028" x="29715.0" y="556.0" curvePoint="false"/>
 <arcpath id="029" x="29715.0" y="502.0" curvePoint="false"/>
 <arcpath id="030" x="27270.0" y="406.0" curvePoint="false"/>
 <arcpath id="031" x="27267.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.when.NOT_GKHasBall to Keeper.GKTask.when.NOT_GKHasBall.held" source="Keeper.GKTask.when.NOT_GKHasBall" target="Keeper.GKTask.when.NOT_GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="27267.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="27264.0" y="406.0" curvePoint="false"/>
 <arcpath id="002" x="25433.0" y="502.0" curvePoint="false"/>
 <arcpath id="003" x="25433.0" y="525.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.when.NOT_GKHasBall to NOT_Keeper.GKHasBall" source="Keeper.GKTask.when.NOT_GKHasBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="27267.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="27270.0" y="406.0" curvePoint="false"/>
 <arcpath id="002" x="29715.0" y="502.0" curvePoint="false"/>
 <arcpath id="003" x="29715.0" y="556.0" curvePoint="false"/>
 <arcpath id="004" x="29715.0" y="652.0" curvePoint="false"/>
 <arcpath id="005" x="29715.0" y="706.0" curvePoint="false"/>
 <arcpath id="006" x="29595.0" y="802.0" curvePoint="false"/>
 <arcpath id="007" x="29595.0" y="856.0" curvePoint="false"/>
 <arcpath id="008" x="29595.0" y="952.0" curvePoint="false"/>
 <arcpath id="009" x="29595.0" y="1006.0" curvePoint="false"/>
 <arcpath id="010" x="29135.0" y="1102.0" curvePoint="false"/>
 <arcpath id="011" x="29135.0" y="1156.0" curvePoint="false"/>
 <arcpath id="012" x="29135.0" y="1252.0" curvePoint="false"/>
 <arcpath id="013" x="29135.0" y="1306.0" curvePoint="false"/>
 <arcpath id="014" x="29135.0" y="1402.0" curvePoint="false"/>
 <arcpath id="015" x="29135.0" y="1456.0" curvePoint="false"/>
 <arcpath id="016" x="29135.0" y="1552.0" curvePoint="false"/>
 <arcpath id="017" x="29135.0" y="1606.0" curvePoint="false"/>
 <arcpath id="018" x="28675.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="28675.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="28675.0" y="1852.0" curvePoint="false"/>
 <arcpath id="021" x="28675.0" y="1906.0" curvePoint="false"/>
 <arcpath id="022" x="28095.0" y="2002.0" curvePoint="false"/>
 <arcpath id="023" x="28095.0" y="2056.0" curvePoint="false"/>
 <arcpath id="024" x="28095.0" y="2152.0" curvePoint="false"/>
 <arcpath id="025" x="28095.0" y="2206.0" curvePoint="false"/>
 <arcpath id="026" x="28095.0" y="2302.0" curvePoint="false"/>
 <arcpath id="027" x="28095.0" y="2356.0" curvePoint="false"/>
 <arcpath id="028" x="28095.0" y="2388.0" curvePoint="false"/>
 <arcpath id="029" x="6332.0" y="2388.0" curvePoint="false"/>
 <arcpath id="030" x="6332.0" y="2452.0" curvePoint="false"/>
 <arcpath id="031" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.when.NOT_GKHasBall.held to Keeper.GKTask.call.GKDefend" source="Keeper.GKTask.when.NOT_GKHasBall.held" target="Keeper.GKTask.call.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25433.0" y="525.0" curvePoint="false"/>
 <arcpath id="001" x="25433.0" y="556.0" curvePoint="false"/>
 <arcpath id="002" x="25433.0" y="652.0" curvePoint="false"/>
 <arcpath id="003" x="25433.0" y="675.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.call.GKDefend to task.Keeper.GKDefend" source="Keeper.GKTask.call.GKDefend" target="task.Keeper.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25433.0" y="675.0" curvePoint="false"/>
 <arcpath id="001" x="25430.0" y="706.0" curvePoint="false"/>
 <arcpath id="002" x="22360.0" y="802.0" curvePoint="false"/>
 <arcpath id="003" x="22360.0" y="825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.call.GKDefend to Keeper.GKDefend.begin" source="Keeper.GKTask.call.GKDefend" target="Keeper.GKDefend.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25433.0" y="675.0" curvePoint="false"/>
 <arcpath id="001" x="25436.0" y="706.0" curvePoint="false"/>
 <arcpath id="002" x="25931.0" y="802.0" curvePoint="false"/>
 <arcpath id="003" x="25931.0" y="825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.begin to Keeper.GKDefend.when.GKSeeBall" source="Keeper.GKDefend.begin" target="Keeper.GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25931.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="25928.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="25893.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="25893.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.GKDefend.when.GKSeeBall" source="Keeper.GKSeeBall" target="Keeper.GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9103.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="9115.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="9115.0" y="3944.0" curvePoint="false"/>
 <arcpath id="003" x="28775.0" y="3944.0" curvePoint="false"/>
 <arcpath id="004" x="28775.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="28775.0" y="3802.0" curvePoint="false"/>
 <arcpath id="006" x="28775.0" y="3706.0" curvePoint="false"/>
 <arcpath id="007" x="28775.0" y="3652.0" curvePoint="false"/>
 <arcpath id="008" x="28775.0" y="3556.0" curvePoint="false"/>
 <arcpath id="009" x="28775.0" y="3502.0" curvePoint="false"/>
 <arcpath id="010" x="28775.0" y="3406.0" curvePoint="false"/>
 <arcpath id="011" x="28775.0" y="3352.0" curvePoint="false"/>
 <arcpath id="012" x="28775.0" y="3256.0" curvePoint="false"/>
 <arcpath id="013" x="28775.0" y="3202.0" curvePoint="false"/>
 <arcpath id="014" x="28775.0" y="3106.0" curvePoint="false"/>
 <arcpath id="015" x="28775.0" y="3052.0" curvePoint="false"/>
 <arcpath id="016" x="28775.0" y="2956.0" curvePoint="false"/>
 <arcpath id="017" x="28775.0" y="2902.0" curvePoint="false"/>
 <arcpath id="018" x="28775.0" y="2806.0" curvePoint="false"/>
 <arcpath id="019" x="28775.0" y="2752.0" curvePoint="false"/>
 <arcpath id="020" x="28775.0" y="2656.0" curvePoint="false"/>
 <arcpath id="021" x="28775.0" y="2602.0" curvePoint="false"/>
 <arcpath id="022" x="29795.0" y="2506.0" curvePoint="false"/>
 <arcpath id="023" x="29795.0" y="2452.0" curvePoint="false"/>
 <arcpath id="024" x="29795.0" y="2356.0" curvePoint="false"/>
 <arcpath id="025" x="29795.0" y="2302.0" curvePoint="false"/>
 <arcpath id="026" x="29795.0" y="2206.0" curvePoint="false"/>
 <arcpath id="027" x="29795.0" y="2152.0" curvePoint="false"/>
 <arcpath id="028" x="29795.0" y="2056.0" curvePoint="false"/>
 <arcpath id="029" x="29795.0" y="2002.0" curvePoint="false"/>
 <arcpath id="030" x="31055.0" y="1906.0" curvePoint="false"/>
 <arcpath id="031" x="31055.0" y="1852.0" curvePoint="false"/>
 <arcpath id="032" x="31055.0" y="1756.0" curvePoint="false"/>
 <arcpath id="033" x="31055.0" y="1702.0" curvePoint="false"/>
 <arcpath id="034" x="31055.0" y="1606.0" curvePoint="false"/>
 <arcpath id="035" x="31055.0" y="1552.0" curvePoint="false"/>
 <arcpath id="036" x="31055.0" y="1456.0" curvePoint="false"/>
 <arcpath id="037" x="31055.0" y="1402.0" curvePoint="false"/>
 <arcpath id="038" x="31055.0" y="1306.0" curvePoint="false"/>
 <arcpath id="039" x="31055.0" y="1252.0" curvePoint="false"/>
 <arcpath id="040" x="31055.0" y="1156.0" curvePoint="false"/>
 <arcpath id="041" x="31055.0" y="1102.0" curvePoint="false"/>
 <arcpath id="042" x="25896.0" y="1006.0" curvePoint="false"/>
 <arcpath id="043" x="25893.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.when.GKSeeBall to Keeper.GKDefend.when.GKSeeBall.held" source="Keeper.GKDefend.when.GKSeeBall" target="Keeper.GKDefend.when.GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25893.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="25890.0" y="1006.0" curvePoint="false"/>
 <arcpath id="002" x="24735.0" y="1102.0" curvePoint="false"/>
 <arcpath id="003" x="24735.0" y="1156.0" curvePoint="false"/>
 <arcpath id="004" x="24753.0" y="1252.0" curvePoint="false"/>
 <arcpath id="005" x="24753.0" y="1275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.when.GKSeeBall to Keeper.GKSeeBall" source="Keeper.GKDefend.when.GKSeeBall" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25893.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="25896.0" y="1006.0" curvePoint="false"/>
 <arcpath id="002" x="31055.0" y="1102.0" curvePoint="false"/>
 <arcpath id="003" x="31055.0" y="1156.0" curvePoint="false"/>
 <arcpath id="004" x="31055.0" y="1252.0" curvePoint="false"/>
 <arcpath id="005" x="31055.0" y="1306.0" curvePoint="false"/>
 <arcpath id="006" x="31055.0" y="1402.0" curvePoint="false"/>
 <arcpath id="007" x="31055.0" y="1456.0" curvePoint="false"/>
 <arcpath id="008" x="31055.0" y="1552.0" curvePoint="false"/>
 <arcpath id="009" x="31055.0" y="1606.0" curvePoint="false"/>
 <arcpath id="010" x="31055.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="31055.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="31055.0" y="1852.0" curvePoint="false"/>
 <arcpath id="013" x="31055.0" y="1906.0" curvePoint="false"/>
 <arcpath id="014" x="29795.0" y="2002.0" curvePoint="false"/>
 <arcpath id="015" x="29795.0" y="2056.0" curvePoint="false"/>
 <arcpath id="016" x="29795.0" y="2152.0" curvePoint="false"/>
 <arcpath id="017" x="29795.0" y="2206.0" curvePoint="false"/>
 <arcpath id="018" x="29795.0" y="2302.0" curvePoint="false"/>
 <arcpath id="019" x="29795.0" y="2356.0" curvePoint="false"/>
 <arcpath id="020" x="29795.0" y="2452.0" curvePoint="false"/>
 <arcpath id="021" x="29795.0" y="2506.0" curvePoint="false"/>
 <arcpath id="022" x="28775.0" y="2602.0" curvePoint="false"/>
 <arcpath id="023" x="28775.0" y="2656.0" curvePoint="false"/>
 <arcpath id="024" x="28775.0" y="2752.0" curvePoint="false"/>
 <arcpath id="025" x="28775.0" y="2806.0" curvePoint="false"/>
 <arcpath id="026" x="28775.0" y="2902.0" curvePoint="false"/>
 <arcpath id="027" x="28775.0" y="2956.0" curvePoint="false"/>
 <arcpath id="028" x="28775.0" y="3052.0" curvePoint="false"/>
 <arcpath id="029" x="28775.0" y="3106.0" curvePoint="false"/>
 <arcpath id="030" x="28775.0" y="3202.0" curvePoint="false"/>
 <arcpath id="031" x="28775.0" y="3256.0" curvePoint="false"/>
 <arcpath id="032" x="28775.0" y="3352.0" curvePoint="false"/>
 <arcpath id="033" x="28775.0" y="3406.0" curvePoint="false"/>
 <arcpath id="034" x="28775.0" y="3502.0" curvePoint="false"/>
 <arcpath id="035" x="28775.0" y="3556.0" curvePoint="false"/>
 <arcpath id="036" x="28775.0" y="3652.0" curvePoint="false"/>
 <arcpath id="037" x="28775.0" y="3706.0" curvePoint="false"/>
 <arcpath id="038" x="28775.0" y="3802.0" curvePoint="false"/>
 <arcpath id="039" x="28775.0" y="3856.0" curvePoint="false"/>
 <arcpath id="040" x="28775.0" y="3944.0" curvePoint="false"/>
 <arcpath id="041" x="9115.0" y="3944.0" curvePoint="false"/>
 <arcpath id="042" x="9115.0" y="3952.0" curvePoint="false"/>
 <arcpath id="043" x="9103.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.when.GKSeeBall.held to Keeper.GKDefend.call.BallInterception" source="Keeper.GKDefend.when.GKSeeBall.held" target="Keeper.GKDefend.call.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24753.0" y="1275.0" curvePoint="false"/>
 <arcpath id="001" x="24753.0" y="1306.0" curvePoint="false"/>
 <arcpath id="002" x="24753.0" y="1402.0" curvePoint="false"/>
 <arcpath id="003" x="24753.0" y="1425.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.call.BallInterception to task.Keeper.BallInterception" source="Keeper.GKDefend.call.BallInterception" target="task.Keeper.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24753.0" y="1425.0" curvePoint="false"/>
 <arcpath id="001" x="24750.0" y="1456.0" curvePoint="false"/>
 <arcpath id="002" x="21155.0" y="1552.0" curvePoint="false"/>
 <arcpath id="003" x="21155.0" y="1606.0" curvePoint="false"/>
 <arcpath id="004" x="21173.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="21173.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.call.BallInterception to Keeper.BallInterception.begin" source="Keeper.GKDefend.call.BallInterception" target="Keeper.BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24753.0" y="1425.0" curvePoint="false"/>
 <arcpath id="001" x="24756.0" y="1456.0" curvePoint="false"/>
 <arcpath id="002" x="25335.0" y="1552.0" curvePoint="false"/>
 <arcpath id="003" x="25335.0" y="1606.0" curvePoint="false"/>
 <arcpath id="004" x="25833.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="25833.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.begin to Keeper.BallInterception.when.BallInPenaltyArea" source="Keeper.BallInterception.begin" target="Keeper.BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25833.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="25824.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="23718.0" y="1852.0" curvePoint="false"/>
 <arcpath id="003" x="23715.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Keeper.BallInterception.when.BallInPenaltyArea" source="BallInPenaltyArea" target="Keeper.BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8023.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8013.4" y="1606.0" curvePoint="false"/>
 <arcpath id="002" x="3805.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="3805.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="23712.0" y="1852.0" curvePoint="false"/>
 <arcpath id="005" x="23715.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea to Keeper.BallInterception.when.BallInPenaltyArea.held" source="Keeper.BallInterception.when.BallInPenaltyArea" target="Keeper.BallInterception.when.BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="23715.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="23715.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="24495.0" y="2002.0" curvePoint="false"/>
 <arcpath id="003" x="24495.0" y="2056.0" curvePoint="false"/>
 <arcpath id="004" x="24773.0" y="2152.0" curvePoint="false"/>
 <arcpath id="005" x="24773.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea to BallInPenaltyArea" source="Keeper.BallInterception.when.BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="23715.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="23712.0" y="1852.0" curvePoint="false"/>
 <arcpath id="002" x="3805.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="3805.0" y="1702.0" curvePoint="false"/>
 <arcpath id="004" x="8013.4" y="1606.0" curvePoint="false"/>
 <arcpath id="005" x="8023.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea.held to Keeper.BallInterception.LeaveOrStay.T0" source="Keeper.BallInterception.when.BallInPenaltyArea.held" target="Keeper.BallInterception.LeaveOrStay.T0"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24773.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="24767.0" y="2206.0" curvePoint="false"/>
 <arcpath id="002" x="24853.0" y="2302.0" curvePoint="false"/>
 <arcpath id="003" x="24853.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T0 to Keeper.BallInterception.LeaveOrStay.T0.taken" source="Keeper.BallInterception.LeaveOrStay.T0" target="Keeper.BallInterception.LeaveOrStay.T0.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24853.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="24853.0" y="2356.0" curvePoint="false"/>
 <arcpath id="002" x="24835.0" y="2452.0" curvePoint="false"/>
 <arcpath id="003" x="24835.0" y="2506.0" curvePoint="false"/>
 <arcpath id="004" x="24853.0" y="2602.0" curvePoint="false"/>
 <arcpath id="005" x="24853.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T0.taken to Keeper.BallInterception.call.LeaveGoal" source="Keeper.BallInterception.LeaveOrStay.T0.taken" target="Keeper.BallInterception.call.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24853.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="24853.0" y="2656.0" curvePoint="false"/>
 <arcpath id="002" x="24853.0" y="2752.0" curvePoint="false"/>
 <arcpath id="003" x="24853.0" y="2775.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.call.LeaveGoal to task.Keeper.LeaveGoal" source="Keeper.BallInterception.call.LeaveGoal" target="task.Keeper.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24853.0" y="2775.0" curvePoint="false"/>
 <arcpath id="001" x="24850.0" y="2806.0" curvePoint="false"/>
 <arcpath id="002" x="22793.0" y="2902.0" curvePoint="false"/>
 <arcpath id="003" x="22793.0" y="2925.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.call.LeaveGoal to Keeper.LeaveGoal.begin" source="Keeper.BallInterception.call.LeaveGoal" target="Keeper.LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24853.0" y="2775.0" curvePoint="false"/>
 <arcpath id="001" x="24856.0" y="2806.0" curvePoint="false"/>
 <arcpath id="002" x="26811.0" y="2902.0" curvePoint="false"/>
 <arcpath id="003" x="26811.0" y="2925.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.begin to Keeper.LeaveGoal.when.NOT_GKClose2Ball" source="Keeper.LeaveGoal.begin" target="Keeper.LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26811.0" y="2925.0" curvePoint="false"/>
 <arcpath id="001" x="26811.0" y="2956.0" curvePoint="false"/>
 <arcpath id="002" x="27136.0" y="3052.0" curvePoint="false"/>
 <arcpath id="003" x="27136.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.LeaveGoal.when.NOT_GKClose2Ball" source="NOT_Keeper.GKClose2Ball" target="Keeper.LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6848.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6854.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="6854.0" y="3940.0" curvePoint="false"/>
 <arcpath id="003" x="26675.0" y="3940.0" curvePoint="false"/>
 <arcpath id="004" x="26675.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="26675.0" y="3802.0" curvePoint="false"/>
 <arcpath id="006" x="26675.0" y="3706.0" curvePoint="false"/>
 <arcpath id="007" x="26675.0" y="3652.0" curvePoint="false"/>
 <arcpath id="008" x="27075.0" y="3556.0" curvePoint="false"/>
 <arcpath id="009" x="27075.0" y="3502.0" curvePoint="false"/>
 <arcpath id="010" x="27075.0" y="3406.0" curvePoint="false"/>
 <arcpath id="011" x="27075.0" y="3352.0" curvePoint="false"/>
 <arcpath id="012" x="27075.0" y="3256.0" curvePoint="false"/>
 <arcpath id="013" x="27075.0" y="3202.0" curvePoint="false"/>
 <arcpath id="014" x="27139.0" y="3106.0" curvePoint="false"/>
 <arcpath id="015" x="27136.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.NOT_GKClose2Ball to Keeper.LeaveGoal.when.NOT_GKClose2Ball.held" source="Keeper.LeaveGoal.when.NOT_GKClose2Ball" target="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="27136.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="27133.0" y="3106.0" curvePoint="false"/>
 <arcpath id="002" x="26395.0" y="3202.0" curvePoint="false"/>
 <arcpath id="003" x="26395.0" y="3256.0" curvePoint="false"/>
 <arcpath id="004" x="26639.0" y="3352.0" curvePoint="false"/>
 <arcpath id="005" x="26639.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.NOT_GKClose2Ball to NOT_Keeper.GKClose2Ball" source="Keeper.LeaveGoal.when.NOT_GKClose2Ball" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="27136.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="27139.0" y="3106.0" curvePoint="false"/>
 <arcpath id="002" x="27075.0" y="3202.0" curvePoint="false"/>
 <arcpath id="003" x="27075.0" y="3256.0" curvePoint="false"/>
 <arcpath id="004" x="27075.0" y="3352.0" curvePoint="false"/>
 <arcpath id="005" x="27075.0" y="3406.0" curvePoint="false"/>
 <arcpath id="006" x="27075.0" y="3502.0" curvePoint="false"/>
 <arcpath id="007" x="27075.0" y="3556.0" curvePoint="false"/>
 <arcpath id="008" x="26675.0" y="3652.0" curvePoint="false"/>
 <arcpath id="009" x="26675.0" y="3706.0" curvePoint="false"/>
 <arcpath id="010" x="26675.0" y="3802.0" curvePoint="false"/>
 <arcpath id="011" x="26675.0" y="3856.0" curvePoint="false"/>
 <arcpath id="012" x="26675.0" y="3940.0" curvePoint="false"/>
 <arcpath id="013" x="6854.0" y="3940.0" curvePoint="false"/>
 <arcpath id="014" x="6854.0" y="3952.0" curvePoint="false"/>
 <arcpath id="015" x="6848.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held to Keeper.LeaveGoal.start.CloseTheShotAngle" source="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held" target="Keeper.LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26639.0" y="3375.0" curvePoint="false"/>
 <arcpath id="001" x="26639.0" y="3406.0" curvePoint="false"/>
 <arcpath id="002" x="26611.0" y="3502.0" curvePoint="false"/>
 <arcpath id="003" x="26611.0" y="3525.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.start.CloseTheShotAngle to action.Keeper.CloseTheShotAngle" source="Keeper.LeaveGoal.start.CloseTheShotAngle" target="action.Keeper.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26611.0" y="3525.0" curvePoint="false"/>
 <arcpath id="001" x="26614.0" y="3556.0" curvePoint="false"/>
 <arcpath id="002" x="26973.0" y="3652.0" curvePoint="false"/>
 <arcpath id="003" x="26973.0" y="3675.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.start.CloseTheShotAngle to Keeper.LeaveGoal.CloseTheShotAngle.running" source="Keeper.LeaveGoal.start.CloseTheShotAngle" target="Keeper.LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26611.0" y="3525.0" curvePoint="false"/>
 <arcpath id="001" x="26608.0" y="3556.0" curvePoint="false"/>
 <arcpath id="002" x="26218.0" y="3652.0" curvePoint="false"/>
 <arcpath id="003" x="26218.0" y="3675.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CloseTheShotAngle to Keeper.LeaveGoal.stop.CloseTheShotAngle" source="action.Keeper.CloseTheShotAngle" target="Keeper.LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26973.0" y="3675.0" curvePoint="false"/>
 <arcpath id="001" x="26979.0" y="3706.0" curvePoint="false"/>
 <arcpath id="002" x="25988.0" y="3802.0" curvePoint="false"/>
 <arcpath id="003" x="25985.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.CloseTheShotAngle.running to Keeper.LeaveGoal.stop.CloseTheShotAngle" source="Keeper.LeaveGoal.CloseTheShotAngle.running" target="Keeper.LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26218.0" y="3675.0" curvePoint="false"/>
 <arcpath id="001" x="26218.0" y="3706.0" curvePoint="false"/>
 <arcpath id="002" x="25982.0" y="3802.0" curvePoint="false"/>
 <arcpath id="003" x="25985.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.LeaveGoal.stop.CloseTheShotAngle" source="Keeper.GKClose2Ball" target="Keeper.LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6667.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6667.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="25982.0" y="3856.0" curvePoint="false"/>
 <arcpath id="003" x="25985.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.CloseTheShotAngle to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.CloseTheShotAngle" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25985.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="25988.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="25375.0" y="3952.0" curvePoint="false"/>
 <arcpath id="003" x="25375.0" y="4006.0" curvePoint="false"/>
 <arcpath id="004" x="25777.0" y="4102.0" curvePoint="false"/>
 <arcpath id="005" x="25777.0" y="4156.0" curvePoint="false"/>
 <arcpath id="006" x="25937.0" y="4252.0" curvePoint="false"/>
 <arcpath id="007" x="25937.0" y="4306.0" curvePoint="false"/>
 <arcpath id="008" x="25744.0" y="4402.0" curvePoint="false"/>
 <arcpath id="009" x="25753.0" y="4425.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.CloseTheShotAngle to Keeper.GKClose2Ball" source="Keeper.LeaveGoal.stop.CloseTheShotAngle" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25985.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="25982.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="6667.0" y="3952.0" curvePoint="false"/>
 <arcpath id="003" x="6667.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.begin to Keeper.LeaveGoal.when.GKClose2Ball" source="Keeper.LeaveGoal.begin" target="Keeper.LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26811.0" y="2925.0" curvePoint="false"/>
 <arcpath id="001" x="26805.0" y="2956.0" curvePoint="false"/>
 <arcpath id="002" x="26470.0" y="3052.0" curvePoint="false"/>
 <arcpath id="003" x="26470.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.LeaveGoal.when.GKClose2Ball" source="Keeper.GKClose2Ball" target="Keeper.LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6667.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6673.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="6673.0" y="3932.0" curvePoint="false"/>
 <arcpath id="003" x="26495.0" y="3932.0" curvePoint="false"/>
 <arcpath id="004" x="26495.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="26495.0" y="3802.0" curvePoint="false"/>
 <arcpath id="006" x="26542.0" y="3706.0" curvePoint="false"/>
 <arcpath id="007" x="26542.0" y="3652.0" curvePoint="false"/>
 <arcpath id="008" x="26573.0" y="3556.0" curvePoint="false"/>
 <arcpath id="009" x="26573.0" y="3502.0" curvePoint="false"/>
 <arcpath id="010" x="26601.0" y="3406.0" curvePoint="false"/>
 <arcpath id="011" x="26601.0" y="3352.0" curvePoint="false"/>
 <arcpath id="012" x="26115.0" y="3256.0" curvePoint="false"/>
 <arcpath id="013" x="26115.0" y="3202.0" curvePoint="false"/>
 <arcpath id="014" x="26473.0" y="3106.0" curvePoint="false"/>
 <arcpath id="015" x="26470.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball to Keeper.LeaveGoal.when.GKClose2Ball.held" source="Keeper.LeaveGoal.when.GKClose2Ball" target="Keeper.LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26470.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="26467.0" y="3106.0" curvePoint="false"/>
 <arcpath id="002" x="25775.0" y="3202.0" curvePoint="false"/>
 <arcpath id="003" x="25775.0" y="3256.0" curvePoint="false"/>
 <arcpath id="004" x="26278.0" y="3352.0" curvePoint="false"/>
 <arcpath id="005" x="26278.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball to Keeper.GKClose2Ball" source="Keeper.LeaveGoal.when.GKClose2Ball" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26470.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="26473.0" y="3106.0" curvePoint="false"/>
 <arcpath id="002" x="26115.0" y="3202.0" curvePoint="false"/>
 <arcpath id="003" x="26115.0" y="3256.0" curvePoint="false"/>
 <arcpath id="004" x="26601.0" y="3352.0" curvePoint="false"/>
 <arcpath id="005" x="26601.0" y="3406.0" curvePoint="false"/>
 <arcpath id="006" x="26573.0" y="3502.0" curvePoint="false"/>
 <arcpath id="007" x="26573.0" y="3556.0" curvePoint="false"/>
 <arcpath id="008" x="26542.0" y="3652.0" curvePoint="false"/>
 <arcpath id="009" x="26542.0" y="3706.0" curvePoint="false"/>
 <arcpath id="010" x="26495.0" y="3802.0" curvePoint="false"/>
 <arcpath id="011" x="26495.0" y="3856.0" curvePoint="false"/>
 <arcpath id="012" x="26495.0" y="3932.0" curvePoint="false"/>
 <arcpath id="013" x="6673.0" y="3932.0" curvePoint="false"/>
 <arcpath id="014" x="6673.0" y="3952.0" curvePoint="false"/>
 <arcpath id="015" x="6667.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball.held to Keeper.LeaveGoal.KickOrCatch.T1" source="Keeper.LeaveGoal.when.GKClose2Ball.held" target="Keeper.LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26278.0" y="3375.0" curvePoint="false"/>
 <arcpath id="001" x="26275.0" y="3406.0" curvePoint="false"/>
 <arcpath id="002" x="26041.0" y="3502.0" curvePoint="false"/>
 <arcpath id="003" x="26041.0" y="3525.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T1 to Keeper.LeaveGoal.KickOrCatch.T1.taken" source="Keeper.LeaveGoal.KickOrCatch.T1" target="Keeper.LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26041.0" y="3525.0" curvePoint="false"/>
 <arcpath id="001" x="26041.0" y="3556.0" curvePoint="false"/>
 <arcpath id="002" x="25089.0" y="3652.0" curvePoint="false"/>
 <arcpath id="003" x="25089.0" y="3675.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T1.taken to Keeper.LeaveGoal.start.KickBall" source="Keeper.LeaveGoal.KickOrCatch.T1.taken" target="Keeper.LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25089.0" y="3675.0" curvePoint="false"/>
 <arcpath id="001" x="25089.0" y="3706.0" curvePoint="false"/>
 <arcpath id="002" x="25380.0" y="3802.0" curvePoint="false"/>
 <arcpath id="003" x="25380.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.start.KickBall to action.Keeper.KickBall" source="Keeper.LeaveGoal.start.KickBall" target="action.Keeper.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25380.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="25377.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="24975.0" y="3952.0" curvePoint="false"/>
 <arcpath id="003" x="24975.0" y="4006.0" curvePoint="false"/>
 <arcpath id="004" x="25590.0" y="4102.0" curvePoint="false"/>
 <arcpath id="005" x="25593.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.start.KickBall to Keeper.LeaveGoal.KickBall.running" source="Keeper.LeaveGoal.start.KickBall" target="Keeper.LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25380.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="25383.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="25455.0" y="3952.0" curvePoint="false"/>
 <arcpath id="003" x="25455.0" y="4006.0" curvePoint="false"/>
 <arcpath id="004" x="25833.0" y="4102.0" curvePoint="false"/>
 <arcpath id="005" x="25833.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.KickBall to Keeper.LeaveGoal.stop.KickBall" source="action.Keeper.KickBall" target="Keeper.LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25593.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="25599.0" y="4156.0" curvePoint="false"/>
 <arcpath id="002" x="25965.0" y="4252.0" curvePoint="false"/>
 <arcpath id="003" x="25965.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.KickBall.running to Keeper.LeaveGoal.stop.KickBall" source="Keeper.LeaveGoal.KickBall.running" target="Keeper.LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25833.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="25833.0" y="4156.0" curvePoint="false"/>
 <arcpath id="002" x="25971.0" y="4252.0" curvePoint="false"/>
 <arcpath id="003" x="25965.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.LeaveGoal.stop.KickBall" source="NOT_Keeper.GKClose2Ball" target="Keeper.LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6848.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6845.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="7078.0" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="7078.0" y="4156.0" curvePoint="false"/>
 <arcpath id="004" x="7078.0" y="4160.0" curvePoint="false"/>
 <arcpath id="005" x="25959.0" y="4160.0" curvePoint="false"/>
 <arcpath id="006" x="25959.0" y="4252.0" curvePoint="false"/>
 <arcpath id="007" x="25965.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.KickBall to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.KickBall" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25965.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="25965.0" y="4306.0" curvePoint="false"/>
 <arcpath id="002" x="25750.0" y="4402.0" curvePoint="false"/>
 <arcpath id="003" x="25753.0" y="4425.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.KickBall to NOT_Keeper.GKClose2Ball" source="Keeper.LeaveGoal.stop.KickBall" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25965.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="25959.0" y="4252.0" curvePoint="false"/>
 <arcpath id="002" x="25959.0" y="4160.0" curvePoint="false"/>
 <arcpath id="003" x="7078.0" y="4160.0" curvePoint="false"/>
 <arcpath id="004" x="7078.0" y="4156.0" curvePoint="false"/>
 <arcpath id="005" x="7078.0" y="4102.0" curvePoint="false"/>
 <arcpath id="006" x="6845.0" y="4006.0" curvePoint="false"/>
 <arcpath id="007" x="6848.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball.held to Keeper.LeaveGoal.KickOrCatch.T2" source="Keeper.LeaveGoal.when.GKClose2Ball.held" target="Keeper.LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26278.0" y="3375.0" curvePoint="false"/>
 <arcpath id="001" x="26281.0" y="3406.0" curvePoint="false"/>
 <arcpath id="002" x="26316.0" y="3502.0" curvePoint="false"/>
 <arcpath id="003" x="26316.0" y="3525.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T2 to Keeper.LeaveGoal.KickOrCatch.T2.taken" source="Keeper.LeaveGoal.KickOrCatch.T2" target="Keeper.LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26316.0" y="3525.0" curvePoint="false"/>
 <arcpath id="001" x="26316.0" y="3556.0" curvePoint="false"/>
 <arcpath id="002" x="25653.0" y="3652.0" curvePoint="false"/>
 <arcpath id="003" x="25653.0" y="3675.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T2.taken to Keeper.LeaveGoal.start.CatchBall" source="Keeper.LeaveGoal.KickOrCatch.T2.taken" target="Keeper.LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25653.0" y="3675.0" curvePoint="false"/>
 <arcpath id="001" x="25653.0" y="3706.0" curvePoint="false"/>
 <arcpath id="002" x="25713.0" y="3802.0" curvePoint="false"/>
 <arcpath id="003" x="25713.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.start.CatchBall to action.Keeper.CatchBall" source="Keeper.LeaveGoal.start.CatchBall" target="action.Keeper.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25713.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="25716.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="25615.0" y="3952.0" curvePoint="false"/>
 <arcpath id="003" x="25615.0" y="4006.0" curvePoint="false"/>
 <arcpath id="004" x="26401.0" y="4102.0" curvePoint="false"/>
 <arcpath id="005" x="26398.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.start.CatchBall to Keeper.LeaveGoal.CatchBall.running" source="Keeper.LeaveGoal.start.CatchBall" target="Keeper.LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25713.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="25710.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="25535.0" y="3952.0" curvePoint="false"/>
 <arcpath id="003" x="25535.0" y="4006.0" curvePoint="false"/>
 <arcpath id="004" x="26112.0" y="4102.0" curvePoint="false"/>
 <arcpath id="005" x="26112.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CatchBall to Keeper.LeaveGoal.stop.CatchBall" source="action.Keeper.CatchBall" target="Keeper.LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26398.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="26410.0" y="4156.0" curvePoint="false"/>
 <arcpath id="002" x="26508.0" y="4252.0" curvePoint="false"/>
 <arcpath id="003" x="26502.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.CatchBall.running to Keeper.LeaveGoal.stop.CatchBall" source="Keeper.LeaveGoal.CatchBall.running" target="Keeper.LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26112.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="26115.0" y="4156.0" curvePoint="false"/>
 <arcpath id="002" x="26502.0" y="4252.0" curvePoint="false"/>
 <arcpath id="003" x="26502.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Keeper.LeaveGoal.stop.CatchBall" source="Keeper.GKHasBall" target="Keeper.LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6163.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6164.714285714285" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="6825.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="6825.0" y="2656.0" curvePoint="false"/>
 <arcpath id="004" x="6745.0" y="2752.0" curvePoint="false"/>
 <arcpath id="005" x="6745.0" y="2806.0" curvePoint="false"/>
 <arcpath id="006" x="7665.0" y="2902.0" curvePoint="false"/>
 <arcpath id="007" x="7665.0" y="2956.0" curvePoint="false"/>
 <arcpath id="008" x="7665.0" y="3052.0" curvePoint="false"/>
 <arcpath id="009" x="7665.0" y="3106.0" curvePoint="false"/>
 <arcpath id="010" x="7665.0" y="3202.0" curvePoint="false"/>
 <arcpath id="011" x="7665.0" y="3256.0" curvePoint="false"/>
 <arcpath id="012" x="7665.0" y="3352.0" curvePoint="false"/>
 <arcpath id="013" x="7665.0" y="3406.0" curvePoint="false"/>
 <arcpath id="014" x="7665.0" y="3502.0" curvePoint="false"/>
 <arcpath id="015" x="7665.0" y="3556.0" curvePoint="false"/>
 <arcpath id="016" x="6985.0" y="3652.0" curvePoint="false"/>
 <arcpath id="017" x="6985.0" y="3706.0" curvePoint="false"/>
 <arcpath id="018" x="6985.0" y="3802.0" curvePoint="false"/>
 <arcpath id="019" x="6985.0" y="3856.0" curvePoint="false"/>
 <arcpath id="020" x="7471.0" y="3952.0" curvePoint="false"/>
 <arcpath id="021" x="7471.0" y="4006.0" curvePoint="false"/>
 <arcpath id="022" x="7559.0" y="4102.0" curvePoint="false"/>
 <arcpath id="023" x="7559.0" y="4156.0" curvePoint="false"/>
 <arcpath id="024" x="26496.0" y="4252.0" curvePoint="false"/>
 <arcpath id="025" x="26502.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.CatchBall" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26502.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="26502.0" y="4306.0" curvePoint="false"/>
 <arcpath id="002" x="25762.0" y="4402.0" curvePoint="false"/>
 <arcpath id="003" x="25753.0" y="4425.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall to Keeper.GKHasBall" source="Keeper.LeaveGoal.stop.CatchBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26502.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="26496.0" y="4252.0" curvePoint="false"/>
 <arcpath id="002" x="7559.0" y="4156.0" curvePoint="false"/>
 <arcpath id="003" x="7559.0" y="4102.0" curvePoint="false"/>
 <arcpath id="004" x="7471.0" y="4006.0" curvePoint="false"/>
 <arcpath id="005" x="7471.0" y="3952.0" curvePoint="false"/>
 <arcpath id="006" x="6985.0" y="3856.0" curvePoint="false"/>
 <arcpath id="007" x="6985.0" y="3802.0" curvePoint="false"/>
 <arcpath id="008" x="6985.0" y="3706.0" curvePoint="false"/>
 <arcpath id="009" x="6985.0" y="3652.0" curvePoint="false"/>
 <arcpath id="010" x="7665.0" y="3556.0" curvePoint="false"/>
 <arcpath id="011" x="7665.0" y="3502.0" curvePoint="false"/>
 <arcpath id="012" x="7665.0" y="3406.0" curvePoint="false"/>
 <arcpath id="013" x="7665.0" y="3352.0" curvePoint="false"/>
 <arcpath id="014" x="7665.0" y="3256.0" curvePoint="false"/>
 <arcpath id="015" x="7665.0" y="3202.0" curvePoint="false"/>
 <arcpath id="016" x="7665.0" y="3106.0" curvePoint="false"/>
 <arcpath id="017" x="7665.0" y="3052.0" curvePoint="false"/>
 <arcpath id="018" x="7665.0" y="2956.0" curvePoint="false"/>
 <arcpath id="019" x="7665.0" y="2902.0" curvePoint="false"/>
 <arcpath id="020" x="6745.0" y="2806.0" curvePoint="false"/>
 <arcpath id="021" x="6745.0" y="2752.0" curvePoint="false"/>
 <arcpath id="022" x="6825.0" y="2656.0" curvePoint="false"/>
 <arcpath id="023" x="6825.0" y="2602.0" curvePoint="false"/>
 <arcpath id="024" x="6164.714285714285" y="2506.0" curvePoint="false"/>
 <arcpath id="025" x="6163.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CatchBall to Keeper.LeaveGoal.stop.CatchBall_2" source="action.Keeper.CatchBall" target="Keeper.LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26398.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="26404.0" y="4156.0" curvePoint="false"/>
 <arcpath id="002" x="26229.0" y="4252.0" curvePoint="false"/>
 <arcpath id="003" x="26223.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.CatchBall.running to Keeper.LeaveGoal.stop.CatchBall_2" source="Keeper.LeaveGoal.CatchBall.running" target="Keeper.LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26112.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="26109.0" y="4156.0" curvePoint="false"/>
 <arcpath id="002" x="26223.0" y="4252.0" curvePoint="false"/>
 <arcpath id="003" x="26223.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.LeaveGoal.stop.CatchBall_2" source="NOT_Keeper.GKClose2Ball" target="Keeper.LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6848.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6851.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="7088.0" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="7088.0" y="4156.0" curvePoint="false"/>
 <arcpath id="004" x="7088.0" y="4164.0" curvePoint="false"/>
 <arcpath id="005" x="26217.0" y="4164.0" curvePoint="false"/>
 <arcpath id="006" x="26217.0" y="4252.0" curvePoint="false"/>
 <arcpath id="007" x="26223.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall_2 to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.CatchBall_2" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26223.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="26223.0" y="4306.0" curvePoint="false"/>
 <arcpath id="002" x="25756.0" y="4402.0" curvePoint="false"/>
 <arcpath id="003" x="25753.0" y="4425.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall_2 to NOT_Keeper.GKClose2Ball" source="Keeper.LeaveGoal.stop.CatchBall_2" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26223.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="26217.0" y="4252.0" curvePoint="false"/>
 <arcpath id="002" x="26217.0" y="4164.0" curvePoint="false"/>
 <arcpath id="003" x="7088.0" y="4164.0" curvePoint="false"/>
 <arcpath id="004" x="7088.0" y="4156.0" curvePoint="false"/>
 <arcpath id="005" x="7088.0" y="4102.0" curvePoint="false"/>
 <arcpath id="006" x="6851.0" y="4006.0" curvePoint="false"/>
 <arcpath id="007" x="6848.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.loop to Keeper.LeaveGoal.loop.exit" source="Keeper.LeaveGoal.loop" target="Keeper.LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25753.0" y="4425.0" curvePoint="false"/>
 <arcpath id="001" x="25750.0" y="4456.0" curvePoint="false"/>
 <arcpath id="002" x="25416.0" y="4552.0" curvePoint="false"/>
 <arcpath id="003" x="25413.0" y="4575.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Keeper.LeaveGoal.loop.exit" source="Keeper.GKHasBall" target="Keeper.LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6163.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6154.428571428572" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="2745.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="2745.0" y="2656.0" curvePoint="false"/>
 <arcpath id="004" x="2745.0" y="2752.0" curvePoint="false"/>
 <arcpath id="005" x="2745.0" y="2806.0" curvePoint="false"/>
 <arcpath id="006" x="3245.0" y="2902.0" curvePoint="false"/>
 <arcpath id="007" x="3245.0" y="2956.0" curvePoint="false"/>
 <arcpath id="008" x="3245.0" y="3052.0" curvePoint="false"/>
 <arcpath id="009" x="3245.0" y="3106.0" curvePoint="false"/>
 <arcpath id="010" x="3485.0" y="3202.0" curvePoint="false"/>
 <arcpath id="011" x="3485.0" y="3256.0" curvePoint="false"/>
 <arcpath id="012" x="3485.0" y="3352.0" curvePoint="false"/>
 <arcpath id="013" x="3485.0" y="3406.0" curvePoint="false"/>
 <arcpath id="014" x="3485.0" y="3502.0" curvePoint="false"/>
 <arcpath id="015" x="3485.0" y="3556.0" curvePoint="false"/>
 <arcpath id="016" x="3485.0" y="3652.0" curvePoint="false"/>
 <arcpath id="017" x="3485.0" y="3706.0" curvePoint="false"/>
 <arcpath id="018" x="3485.0" y="3802.0" curvePoint="false"/>
 <arcpath id="019" x="3485.0" y="3856.0" curvePoint="false"/>
 <arcpath id="020" x="3485.0" y="3952.0" curvePoint="false"/>
 <arcpath id="021" x="3485.0" y="4006.0" curvePoint="false"/>
 <arcpath id="022" x="3485.0" y="4102.0" curvePoint="false"/>
 <arcpath id="023" x="3485.0" y="4156.0" curvePoint="false"/>
 <arcpath id="024" x="3485.0" y="4252.0" curvePoint="false"/>
 <arcpath id="025" x="3485.0" y="4306.0" curvePoint="false"/>
 <arcpath id="026" x="3485.0" y="4402.0" curvePoint="false"/>
 <arcpath id="027" x="3485.0" y="4456.0" curvePoint="false"/>
 <arcpath id="028" x="25410.0" y="4552.0" curvePoint="false"/>
 <arcpath id="029" x="25413.0" y="4575.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.loop.exit to Keeper.LeaveGoal.end" source="Keeper.LeaveGoal.loop.exit" target="Keeper.LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25413.0" y="4575.0" curvePoint="false"/>
 <arcpath id="001" x="25413.0" y="4606.0" curvePoint="false"/>
 <arcpath id="002" x="25413.0" y="4702.0" curvePoint="false"/>
 <arcpath id="003" x="25413.0" y="4725.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.loop.exit to Keeper.GKHasBall" source="Keeper.LeaveGoal.loop.exit" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25413.0" y="4575.0" curvePoint="false"/>
 <arcpath id="001" x="25410.0" y="4552.0" curvePoint="false"/>
 <arcpath id="002" x="3485.0" y="4456.0" curvePoint="false"/>
 <arcpath id="003" x="3485.0" y="4402.0" curvePoint="false"/>
 <arcpath id="004" x="3485.0" y="4306.0" curvePoint="false"/>
 <arcpath id="005" x="3485.0" y="4252.0" curvePoint="false"/>
 <arcpath id="006" x="3485.0" y="4156.0" curvePoint="false"/>
 <arcpath id="007" x="3485.0" y="4102.0" curvePoint="false"/>
 <arcpath id="008" x="3485.0" y="4006.0" curvePoint="false"/>
 <arcpath id="009" x="3485.0" y="3952.0" curvePoint="false"/>
 <arcpath id="010" x="3485.0" y="3856.0" curvePoint="false"/>
 <arcpath id="011" x="3485.0" y="3802.0" curvePoint="false"/>
 <arcpath id="012" x="3485.0" y="3706.0" curvePoint="false"/>
 <arcpath id="013" x="3485.0" y="3652.0" curvePoint="false"/>
 <arcpath id="014" x="3485.0" y="3556.0" curvePoint="false"/>
 <arcpath id="015" x="3485.0" y="3502.0" curvePoint="false"/>
 <arcpath id="016" x="3485.0" y="3406.0" curvePoint="false"/>
 <arcpath id="017" x="3485.0" y="3352.0" curvePoint="false"/>
 <arcpath id="018" x="3485.0" y="3256.0" curvePoint="false"/>
 <arcpath id="019" x="3485.0" y="3202.0" curvePoint="false"/>
 <arcpath id="020" x="3245.0" y="3106.0" curvePoint="false"/>
 <arcpath id="021" x="3245.0" y="3052.0" curvePoint="false"/>
 <arcpath id="022" x="3245.0" y="2956.0" curvePoint="false"/>
 <arcpath id="023" x="3245.0" y="2902.0" curvePoint="false"/>
 <arcpath id="024" x="2745.0" y="2806.0" curvePoint="false"/>
 <arcpath id="025" x="2745.0" y="2752.0" curvePoint="false"/>
 <arcpath id="026" x="2745.0" y="2656.0" curvePoint="false"/>
 <arcpath id="027" x="2745.0" y="2602.0" curvePoint="false"/>
 <arcpath id="028" x="6154.428571428572" y="2506.0" curvePoint="false"/>
 <arcpath id="029" x="6163.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.loop to Keeper.LeaveGoal.loop.again" source="Keeper.LeaveGoal.loop" target="Keeper.LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25753.0" y="4425.0" curvePoint="false"/>
 <arcpath id="001" x="25756.0" y="4456.0" curvePoint="false"/>
 <arcpath id="002" x="26053.0" y="4552.0" curvePoint="false"/>
 <arcpath id="003" x="26053.0" y="4575.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.LeaveGoal.loop.again" source="NOT_Keeper.GKHasBall" target="Keeper.LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6317.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="8785.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="8785.0" y="2656.0" curvePoint="false"/>
 <arcpath id="004" x="8785.0" y="2752.0" curvePoint="false"/>
 <arcpath id="005" x="8785.0" y="2806.0" curvePoint="false"/>
 <arcpath id="006" x="8785.0" y="2902.0" curvePoint="false"/>
 <arcpath id="007" x="8785.0" y="2956.0" curvePoint="false"/>
 <arcpath id="008" x="8785.0" y="3052.0" curvePoint="false"/>
 <arcpath id="009" x="8785.0" y="3106.0" curvePoint="false"/>
 <arcpath id="010" x="8785.0" y="3202.0" curvePoint="false"/>
 <arcpath id="011" x="8785.0" y="3256.0" curvePoint="false"/>
 <arcpath id="012" x="8785.0" y="3352.0" curvePoint="false"/>
 <arcpath id="013" x="8785.0" y="3406.0" curvePoint="false"/>
 <arcpath id="014" x="8785.0" y="3502.0" curvePoint="false"/>
 <arcpath id="015" x="8785.0" y="3556.0" curvePoint="false"/>
 <arcpath id="016" x="8785.0" y="3652.0" curvePoint="false"/>
 <arcpath id="017" x="8785.0" y="3706.0" curvePoint="false"/>
 <arcpath id="018" x="8785.0" y="3802.0" curvePoint="false"/>
 <arcpath id="019" x="8785.0" y="3856.0" curvePoint="false"/>
 <arcpath id="020" x="8785.0" y="3952.0" curvePoint="false"/>
 <arcpath id="021" x="8785.0" y="4006.0" curvePoint="false"/>
 <arcpath id="022" x="7599.0" y="4102.0" curvePoint="false"/>
 <arcpath id="023" x="7599.0" y="4156.0" curvePoint="false"/>
 <arcpath id="024" x="6725.0" y="4252.0" curvePoint="false"/>
 <arcpath id="025" x="6725.0" y="4306.0" curvePoint="false"/>
 <arcpath id="026" x="6725.0" y="4402.0" curvePoint="false"/>
 <arcpath id="027" x="6725.0" y="4456.0" curvePoint="false"/>
 <arcpath id="028" x="26047.0" y="4552.0" curvePoint="false"/>
 <arcpath id="029" x="26053.0" y="4575.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.loop.again to Keeper.LeaveGoal.begin" source="Keeper.LeaveGoal.loop.again" target="Keeper.LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26053.0" y="4575.0" curvePoint="false"/>
 <arcpath id="001" x="26059.0" y="4552.0" curvePoint="false"/>
 <arcpath id="002" x="28945.0" y="4456.0" curvePoint="false"/>
 <arcpath id="003" x="28945.0" y="4402.0" curvePoint="false"/>
 <arcpath id="004" x="28945.0" y="4306.0" curvePoint="false"/>
 <arcpath id="005" x="28945.0" y="4252.0" curvePoint="false"/>
 <arcpath id="006" x="28945.0" y="4156.0" curvePoint="false"/>
 <arcpath id="007" x="28945.0" y="4102.0" curvePoint="false"/>
 <arcpath id="008" x="28945.0" y="4006.0" curvePoint="false"/>
 <arcpath id="009" x="28945.0" y="3952.0" curvePoint="false"/>
 <arcpath id="010" x="28945.0" y="3856.0" curvePoint="false"/>
 <arcpath id="011" x="28945.0" y="3802.0" curvePoint="false"/>
 <arcpath id="012" x="28945.0" y="3706.0" curvePoint="false"/>
 <arcpath id="013" x="28945.0" y="3652.0" curvePoint="false"/>
 <arcpath id="014" x="28945.0" y="3556.0" curvePoint="false"/>
 <arcpath id="015" x="28945.0" y="3502.0" curvePoint="false"/>
 <arcpath id="016" x="28945.0" y="3406.0" curvePoint="false"/>
 <arcpath id="017" x="28945.0" y="3352.0" curvePoint="false"/>
 <arcpath id="018" x="28945.0" y="3256.0" curvePoint="false"/>
 <arcpath id="019" x="28945.0" y="3202.0" curvePoint="false"/>
 <arcpath id="020" x="28945.0" y="3106.0" curvePoint="false"/>
 <arcpath id="021" x="28945.0" y="3052.0" curvePoint="false"/>
 <arcpath id="022" x="26817.0" y="2956.0" curvePoint="false"/>
 <arcpath id="023" x="26811.0" y="2925.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.loop.again to NOT_Keeper.GKHasBall" source="Keeper.LeaveGoal.loop.again" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26053.0" y="4575.0" curvePoint="false"/>
 <arcpath id="001" x="26047.0" y="4552.0" curvePoint="false"/>
 <arcpath id="002" x="6725.0" y="4456.0" curvePoint="false"/>
 <arcpath id="003" x="6725.0" y="4402.0" curvePoint="false"/>
 <arcpath id="004" x="6725.0" y="4306.0" curvePoint="false"/>
 <arcpath id="005" x="6725.0" y="4252.0" curvePoint="false"/>
 <arcpath id="006" x="7599.0" y="4156.0" curvePoint="false"/>
 <arcpath id="007" x="7599.0" y="4102.0" curvePoint="false"/>
 <arcpath id="008" x="8785.0" y="4006.0" curvePoint="false"/>
 <arcpath id="009" x="8785.0" y="3952.0" curvePoint="false"/>
 <arcpath id="010" x="8785.0" y="3856.0" curvePoint="false"/>
 <arcpath id="011" x="8785.0" y="3802.0" curvePoint="false"/>
 <arcpath id="012" x="8785.0" y="3706.0" curvePoint="false"/>
 <arcpath id="013" x="8785.0" y="3652.0" curvePoint="false"/>
 <arcpath id="014" x="8785.0" y="3556.0" curvePoint="false"/>
 <arcpath id="015" x="8785.0" y="3502.0" curvePoint="false"/>
 <arcpath id="016" x="8785.0" y="3406.0" curvePoint="false"/>
 <arcpath id="017" x="8785.0" y="3352.0" curvePoint="false"/>
 <arcpath id="018" x="8785.0" y="3256.0" curvePoint="false"/>
 <arcpath id="019" x="8785.0" y="3202.0" curvePoint="false"/>
 <arcpath id="020" x="8785.0" y="3106.0" curvePoint="false"/>
 <arcpath id="021" x="8785.0" y="3052.0" curvePoint="false"/>
 <arcpath id="022" x="8785.0" y="2956.0" curvePoint="false"/>
 <arcpath id="023" x="8785.0" y="2902.0" curvePoint="false"/>
 <arcpath id="024" x="8785.0" y="2806.0" curvePoint="false"/>
 <arcpath id="025" x="8785.0" y="2752.0" curvePoint="false"/>
 <arcpath id="026" x="8785.0" y="2656.0" curvePoint="false"/>
 <arcpath id="027" x="8785.0" y="2602.0" curvePoint="false"/>
 <arcpath id="028" x="6317.0" y="2506.0" curvePoint="false"/>
 <arcpath id="029" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.end to Keeper.LeaveGoal.finish" source="Keeper.LeaveGoal.end" target="Keeper.LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25413.0" y="4725.0" curvePoint="false"/>
 <arcpath id="001" x="25413.0" y="4756.0" curvePoint="false"/>
 <arcpath id="002" x="25156.0" y="4852.0" curvePoint="false"/>
 <arcpath id="003" x="25153.0" y="4875.0" curvePoint="false"/>
</arc>
<arc id="task.Keeper.LeaveGoal to Keeper.LeaveGoal.finish" source="task.Keeper.LeaveGoal" target="Keeper.LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="22793.0" y="2925.0" curvePoint="false"/>
 <arcpath id="001" x="22793.0" y="2956.0" curvePoint="false"/>
 <arcpath id="002" x="22615.0" y="3052.0" curvePoint="false"/>
 <arcpath id="003" x="22615.0" y="3106.0" curvePoint="false"/>
 <arcpath id="004" x="22935.0" y="3202.0" curvePoint="false"/>
 <arcpath id="005" x="22935.0" y="3256.0" curvePoint="false"/>
 <arcpath id="006" x="22935.0" y="3352.0" curvePoint="false"/>
 <arcpath id="007" x="22935.0" y="3406.0" curvePoint="false"/>
 <arcpath id="008" x="22935.0" y="3502.0" curvePoint="false"/>
 <arcpath id="009" x="22935.0" y="3556.0" curvePoint="false"/>
 <arcpath id="010" x="22935.0" y="3652.0" curvePoint="false"/>
 <arcpath id="011" x="22935.0" y="3706.0" curvePoint="false"/>
 <arcpath id="012" x="22935.0" y="3802.0" curvePoint="false"/>
 <arcpath id="013" x="22935.0" y="3856.0" curvePoint="false"/>
 <arcpath id="014" x="22935.0" y="3952.0" curvePoint="false"/>
 <arcpath id="015" x="22935.0" y="4006.0" curvePoint="false"/>
 <arcpath id="016" x="22935.0" y="4102.0" curvePoint="false"/>
 <arcpath id="017" x="22935.0" y="4156.0" curvePoint="false"/>
 <arcpath id="018" x="22935.0" y="4252.0" curvePoint="false"/>
 <arcpath id="019" x="22935.0" y="4306.0" curvePoint="false"/>
 <arcpath id="020" x="22935.0" y="4402.0" curvePoint="false"/>
 <arcpath id="021" x="22935.0" y="4456.0" curvePoint="false"/>
 <arcpath id="022" x="22935.0" y="4552.0" curvePoint="false"/>
 <arcpath id="023" x="22935.0" y="4606.0" curvePoint="false"/>
 <arcpath id="024" x="22935.0" y="4702.0" curvePoint="false"/>
 <arcpath id="025" x="22935.0" y="4756.0" curvePoint="false"/>
 <arcpath id="026" x="25150.0" y="4852.0" curvePoint="false"/>
 <arcpath id="027" x="25153.0" y="4875.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.finish to Keeper.BallInterception.loop" source="Keeper.LeaveGoal.finish" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25153.0" y="4875.0" curvePoint="false"/>
 <arcpath id="001" x="25153.0" y="4906.0" curvePoint="false"/>
 <arcpath id="002" x="25241.0" y="5002.0" curvePoint="false"/>
 <arcpath id="003" x="25253.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea.held to Keeper.BallInterception.LeaveOrStay.T1" source="Keeper.BallInterception.when.BallInPenaltyArea.held" target="Keeper.BallInterception.LeaveOrStay.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24773.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="24773.0" y="2206.0" curvePoint="false"/>
 <arcpath id="002" x="25177.0" y="2302.0" curvePoint="false"/>
 <arcpath id="003" x="25177.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T1 to Keeper.BallInterception.LeaveOrStay.T1.taken" source="Keeper.BallInterception.LeaveOrStay.T1" target="Keeper.BallInterception.LeaveOrStay.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25177.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="25177.0" y="2356.0" curvePoint="false"/>
 <arcpath id="002" x="25095.0" y="2452.0" curvePoint="false"/>
 <arcpath id="003" x="25095.0" y="2506.0" curvePoint="false"/>
 <arcpath id="004" x="25219.0" y="2602.0" curvePoint="false"/>
 <arcpath id="005" x="25219.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T1.taken to Keeper.BallInterception.start.DefendOnGoalLine" source="Keeper.BallInterception.LeaveOrStay.T1.taken" target="Keeper.BallInterception.start.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25219.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="25219.0" y="2656.0" curvePoint="false"/>
 <arcpath id="002" x="25177.0" y="2752.0" curvePoint="false"/>
 <arcpath id="003" x="25177.0" y="2775.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine to action.Keeper.DefendOnGoalLine" source="Keeper.BallInterception.start.DefendOnGoalLine" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25177.0" y="2775.0" curvePoint="false"/>
 <arcpath id="001" x="25180.0" y="2806.0" curvePoint="false"/>
 <arcpath id="002" x="26135.0" y="2902.0" curvePoint="false"/>
 <arcpath id="003" x="26135.0" y="2956.0" curvePoint="false"/>
 <arcpath id="004" x="26086.0" y="3052.0" curvePoint="false"/>
 <arcpath id="005" x="26086.0" y="3106.0" curvePoint="false"/>
 <arcpath id="006" x="25935.0" y="3202.0" curvePoint="false"/>
 <arcpath id="007" x="25935.0" y="3256.0" curvePoint="false"/>
 <arcpath id="008" x="26591.0" y="3352.0" curvePoint="false"/>
 <arcpath id="009" x="26591.0" y="3406.0" curvePoint="false"/>
 <arcpath id="010" x="26563.0" y="3502.0" curvePoint="false"/>
 <arcpath id="011" x="26563.0" y="3556.0" curvePoint="false"/>
 <arcpath id="012" x="25966.0" y="3652.0" curvePoint="false"/>
 <arcpath id="013" x="25960.0" y="3675.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine to Keeper.BallInterception.DefendOnGoalLine.running" source="Keeper.BallInterception.start.DefendOnGoalLine" target="Keeper.BallInterception.DefendOnGoalLine.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25177.0" y="2775.0" curvePoint="false"/>
 <arcpath id="001" x="25174.0" y="2806.0" curvePoint="false"/>
 <arcpath id="002" x="23233.0" y="2902.0" curvePoint="false"/>
 <arcpath id="003" x="23233.0" y="2925.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.BallInterception.stop.DefendOnGoalLine" source="action.Keeper.DefendOnGoalLine" target="Keeper.BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25960.0" y="3675.0" curvePoint="false"/>
 <arcpath id="001" x="25972.0" y="3706.0" curvePoint="false"/>
 <arcpath id="002" x="24993.0" y="3802.0" curvePoint="false"/>
 <arcpath id="003" x="24987.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.DefendOnGoalLine.running to Keeper.BallInterception.stop.DefendOnGoalLine" source="Keeper.BallInterception.DefendOnGoalLine.running" target="Keeper.BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="23233.0" y="2925.0" curvePoint="false"/>
 <arcpath id="001" x="23233.0" y="2956.0" curvePoint="false"/>
 <arcpath id="002" x="23215.0" y="3052.0" curvePoint="false"/>
 <arcpath id="003" x="23215.0" y="3106.0" curvePoint="false"/>
 <arcpath id="004" x="23455.0" y="3202.0" curvePoint="false"/>
 <arcpath id="005" x="23455.0" y="3256.0" curvePoint="false"/>
 <arcpath id="006" x="23455.0" y="3352.0" curvePoint="false"/>
 <arcpath id="007" x="23455.0" y="3406.0" curvePoint="false"/>
 <arcpath id="008" x="23455.0" y="3502.0" curvePoint="false"/>
 <arcpath id="009" x="23455.0" y="3556.0" curvePoint="false"/>
 <arcpath id="010" x="25031.0" y="3652.0" curvePoint="false"/>
 <arcpath id="011" x="25031.0" y="3706.0" curvePoint="false"/>
 <arcpath id="012" x="24987.0" y="3802.0" curvePoint="false"/>
 <arcpath id="013" x="24987.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to Keeper.BallInterception.stop.DefendOnGoalLine" source="NOT_BallInPenaltyArea" target="Keeper.BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8190.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8181.428571428572" y="1606.0" curvePoint="false"/>
 <arcpath id="002" x="1845.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1845.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="1845.0" y="1852.0" curvePoint="false"/>
 <arcpath id="005" x="1845.0" y="1906.0" curvePoint="false"/>
 <arcpath id="006" x="3005.0" y="2002.0" curvePoint="false"/>
 <arcpath id="007" x="3005.0" y="2056.0" curvePoint="false"/>
 <arcpath id="008" x="3005.0" y="2152.0" curvePoint="false"/>
 <arcpath id="009" x="3005.0" y="2206.0" curvePoint="false"/>
 <arcpath id="010" x="3005.0" y="2302.0" curvePoint="false"/>
 <arcpath id="011" x="3005.0" y="2356.0" curvePoint="false"/>
 <arcpath id="012" x="3005.0" y="2452.0" curvePoint="false"/>
 <arcpath id="013" x="3005.0" y="2506.0" curvePoint="false"/>
 <arcpath id="014" x="3005.0" y="2602.0" curvePoint="false"/>
 <arcpath id="015" x="3005.0" y="2656.0" curvePoint="false"/>
 <arcpath id="016" x="3005.0" y="2752.0" curvePoint="false"/>
 <arcpath id="017" x="3005.0" y="2806.0" curvePoint="false"/>
 <arcpath id="018" x="3525.0" y="2902.0" curvePoint="false"/>
 <arcpath id="019" x="3525.0" y="2956.0" curvePoint="false"/>
 <arcpath id="020" x="3525.0" y="3052.0" curvePoint="false"/>
 <arcpath id="021" x="3525.0" y="3106.0" curvePoint="false"/>
 <arcpath id="022" x="3765.0" y="3202.0" curvePoint="false"/>
 <arcpath id="023" x="3765.0" y="3256.0" curvePoint="false"/>
 <arcpath id="024" x="3765.0" y="3352.0" curvePoint="false"/>
 <arcpath id="025" x="3765.0" y="3406.0" curvePoint="false"/>
 <arcpath id="026" x="3765.0" y="3502.0" curvePoint="false"/>
 <arcpath id="027" x="3765.0" y="3556.0" curvePoint="false"/>
 <arcpath id="028" x="4725.0" y="3652.0" curvePoint="false"/>
 <arcpath id="029" x="4725.0" y="3706.0" curvePoint="false"/>
 <arcpath id="030" x="24981.0" y="3802.0" curvePoint="false"/>
 <arcpath id="031" x="24987.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.DefendOnGoalLine" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24987.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="24987.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="24435.0" y="3952.0" curvePoint="false"/>
 <arcpath id="003" x="24435.0" y="4006.0" curvePoint="false"/>
 <arcpath id="004" x="25235.0" y="4102.0" curvePoint="false"/>
 <arcpath id="005" x="25235.0" y="4156.0" curvePoint="false"/>
 <arcpath id="006" x="25235.0" y="4252.0" curvePoint="false"/>
 <arcpath id="007" x="25235.0" y="4306.0" curvePoint="false"/>
 <arcpath id="008" x="25235.0" y="4402.0" curvePoint="false"/>
 <arcpath id="009" x="25235.0" y="4456.0" curvePoint="false"/>
 <arcpath id="010" x="25645.0" y="4552.0" curvePoint="false"/>
 <arcpath id="011" x="25645.0" y="4606.0" curvePoint="false"/>
 <arcpath id="012" x="25603.0" y="4702.0" curvePoint="false"/>
 <arcpath id="013" x="25603.0" y="4756.0" curvePoint="false"/>
 <arcpath id="014" x="25595.0" y="4852.0" curvePoint="false"/>
 <arcpath id="015" x="25595.0" y="4906.0" curvePoint="false"/>
 <arcpath id="016" x="25255.4" y="5002.0" curvePoint="false"/>
 <arcpath id="017" x="25253.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine to NOT_BallInPenaltyArea" source="Keeper.BallInterception.stop.DefendOnGoalLine" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24987.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="24981.0" y="3802.0" curvePoint="false"/>
 <arcpath id="002" x="4725.0" y="3706.0" curvePoint="false"/>
 <arcpath id="003" x="4725.0" y="3652.0" curvePoint="false"/>
 <arcpath id="004" x="3765.0" y="3556.0" curvePoint="false"/>
 <arcpath id="005" x="3765.0" y="3502.0" curvePoint="false"/>
 <arcpath id="006" x="3765.0" y="3406.0" curvePoint="false"/>
 <arcpath id="007" x="3765.0" y="3352.0" curvePoint="false"/>
 <arcpath id="008" x="3765.0" y="3256.0" curvePoint="false"/>
 <arcpath id="009" x="3765.0" y="3202.0" curvePoint="false"/>
 <arcpath id="010" x="3525.0" y="3106.0" curvePoint="false"/>
 <arcpath id="011" x="3525.0" y="3052.0" curvePoint="false"/>
 <arcpath id="012" x="3525.0" y="2956.0" curvePoint="false"/>
 <arcpath id="013" x="3525.0" y="2902.0" curvePoint="false"/>
 <arcpath id="014" x="3005.0" y="2806.0" curvePoint="false"/>
 <arcpath id="015" x="3005.0" y="2752.0" curvePoint="false"/>
 <arcpath id="016" x="3005.0" y="2656.0" curvePoint="false"/>
 <arcpath id="017" x="3005.0" y="2602.0" curvePoint="false"/>
 <arcpath id="018" x="3005.0" y="2506.0" curvePoint="false"/>
 <arcpath id="019" x="3005.0" y="2452.0" curvePoint="false"/>
 <arcpath id="020" x="3005.0" y="2356.0" curvePoint="false"/>
 <arcpath id="021" x="3005.0" y="2302.0" curvePoint="false"/>
 <arcpath id="022" x="3005.0" y="2206.0" curvePoint="false"/>
 <arcpath id="023" x="3005.0" y="2152.0" curvePoint="false"/>
 <arcpath id="024" x="3005.0" y="2056.0" curvePoint="false"/>
 <arcpath id="025" x="3005.0" y="2002.0" curvePoint="false"/>
 <arcpath id="026" x="1845.0" y="1906.0" curvePoint="false"/>
 <arcpath id="027" x="1845.0" y="1852.0" curvePoint="false"/>
 <arcpath id="028" x="1845.0" y="1756.0" curvePoint="false"/>
 <arcpath id="029" x="1845.0" y="1702.0" curvePoint="false"/>
 <arcpath id="030" x="8181.428571428572" y="1606.0" curvePoint="false"/>
 <arcpath id="031" x="8190.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea.held to Keeper.BallInterception.LeaveOrStay.Back" source="Keeper.BallInterception.when.BallInPenaltyArea.held" target="Keeper.BallInterception.LeaveOrStay.Back"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24773.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="24779.0" y="2206.0" curvePoint="false"/>
 <arcpath id="002" x="25501.0" y="2302.0" curvePoint="false"/>
 <arcpath id="003" x="25501.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.LeaveOrStay.Back to Keeper.BallInterception.LeaveOrStay.Back.taken" source="Keeper.BallInterception.LeaveOrStay.Back" target="Keeper.BallInterception.LeaveOrStay.Back.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25501.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="25501.0" y="2356.0" curvePoint="false"/>
 <arcpath id="002" x="25235.0" y="2452.0" curvePoint="false"/>
 <arcpath id="003" x="25235.0" y="2506.0" curvePoint="false"/>
 <arcpath id="004" x="25713.0" y="2602.0" curvePoint="false"/>
 <arcpath id="005" x="25713.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.LeaveOrStay.Back.taken to Keeper.BallInterception.start.Go2HomePosition" source="Keeper.BallInterception.LeaveOrStay.Back.taken" target="Keeper.BallInterception.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25713.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="25713.0" y="2656.0" curvePoint="false"/>
 <arcpath id="002" x="25713.0" y="2752.0" curvePoint="false"/>
 <arcpath id="003" x="25713.0" y="2775.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition to action.Keeper.Go2HomePosition" source="Keeper.BallInterception.start.Go2HomePosition" target="action.Keeper.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25713.0" y="2775.0" curvePoint="false"/>
 <arcpath id="001" x="25716.0" y="2806.0" curvePoint="false"/>
 <arcpath id="002" x="26534.0" y="2902.0" curvePoint="false"/>
 <arcpath id="003" x="26540.0" y="2925.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition to Keeper.BallInterception.Go2HomePosition.running" source="Keeper.BallInterception.start.Go2HomePosition" target="Keeper.BallInterception.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25713.0" y="2775.0" curvePoint="false"/>
 <arcpath id="001" x="25710.0" y="2806.0" curvePoint="false"/>
 <arcpath id="002" x="26163.0" y="2902.0" curvePoint="false"/>
 <arcpath id="003" x="26163.0" y="2925.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.Go2HomePosition to Keeper.BallInterception.stop.Go2HomePosition" source="action.Keeper.Go2HomePosition" target="Keeper.BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26540.0" y="2925.0" curvePoint="false"/>
 <arcpath id="001" x="26543.0" y="2956.0" curvePoint="false"/>
 <arcpath id="002" x="26117.0" y="3052.0" curvePoint="false"/>
 <arcpath id="003" x="26114.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.Go2HomePosition.running to Keeper.BallInterception.stop.Go2HomePosition" source="Keeper.BallInterception.Go2HomePosition.running" target="Keeper.BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26163.0" y="2925.0" curvePoint="false"/>
 <arcpath id="001" x="26163.0" y="2956.0" curvePoint="false"/>
 <arcpath id="002" x="26111.0" y="3052.0" curvePoint="false"/>
 <arcpath id="003" x="26114.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.BallInterception.stop.Go2HomePosition" source="Keeper.GKInPosition" target="Keeper.BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6723.0" y="3225.0" curvePoint="false"/>
 <arcpath id="001" x="6726.0" y="3202.0" curvePoint="false"/>
 <arcpath id="002" x="26111.0" y="3106.0" curvePoint="false"/>
 <arcpath id="003" x="26114.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition to Keeper.BallInterception.after.Go2HomePosition" source="Keeper.BallInterception.stop.Go2HomePosition" target="Keeper.BallInterception.after.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26114.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="26117.0" y="3106.0" curvePoint="false"/>
 <arcpath id="002" x="25295.0" y="3202.0" curvePoint="false"/>
 <arcpath id="003" x="25295.0" y="3256.0" curvePoint="false"/>
 <arcpath id="004" x="25528.0" y="3352.0" curvePoint="false"/>
 <arcpath id="005" x="25528.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition to Keeper.GKInPosition" source="Keeper.BallInterception.stop.Go2HomePosition" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26114.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="26111.0" y="3106.0" curvePoint="false"/>
 <arcpath id="002" x="6726.0" y="3202.0" curvePoint="false"/>
 <arcpath id="003" x="6723.0" y="3225.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.after.Go2HomePosition to Keeper.BallInterception.start.DefendOnGoalLine_2" source="Keeper.BallInterception.after.Go2HomePosition" target="Keeper.BallInterception.start.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25528.0" y="3375.0" curvePoint="false"/>
 <arcpath id="001" x="25528.0" y="3406.0" curvePoint="false"/>
 <arcpath id="002" x="25253.0" y="3502.0" curvePoint="false"/>
 <arcpath id="003" x="25253.0" y="3525.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_2 to action.Keeper.DefendOnGoalLine" source="Keeper.BallInterception.start.DefendOnGoalLine_2" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25253.0" y="3525.0" curvePoint="false"/>
 <arcpath id="001" x="25256.0" y="3556.0" curvePoint="false"/>
 <arcpath id="002" x="25954.0" y="3652.0" curvePoint="false"/>
 <arcpath id="003" x="25960.0" y="3675.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_2 to Keeper.BallInterception.DefendOnGoalLine.running_2" source="Keeper.BallInterception.start.DefendOnGoalLine_2" target="Keeper.BallInterception.DefendOnGoalLine.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25253.0" y="3525.0" curvePoint="false"/>
 <arcpath id="001" x="25250.0" y="3556.0" curvePoint="false"/>
 <arcpath id="002" x="24253.0" y="3652.0" curvePoint="false"/>
 <arcpath id="003" x="24253.0" y="3675.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.BallInterception.stop.DefendOnGoalLine_2" source="action.Keeper.DefendOnGoalLine" target="Keeper.BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25960.0" y="3675.0" curvePoint="false"/>
 <arcpath id="001" x="25964.0" y="3706.0" curvePoint="false"/>
 <arcpath id="002" x="24239.0" y="3802.0" curvePoint="false"/>
 <arcpath id="003" x="24233.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.DefendOnGoalLine.running_2 to Keeper.BallInterception.stop.DefendOnGoalLine_2" source="Keeper.BallInterception.DefendOnGoalLine.running_2" target="Keeper.BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24253.0" y="3675.0" curvePoint="false"/>
 <arcpath id="001" x="24253.0" y="3706.0" curvePoint="false"/>
 <arcpath id="002" x="24233.0" y="3802.0" curvePoint="false"/>
 <arcpath id="003" x="24233.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to Keeper.BallInterception.stop.DefendOnGoalLine_2" source="NOT_BallInPenaltyArea" target="Keeper.BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8190.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8178.0" y="1606.0" curvePoint="false"/>
 <arcpath id="002" x="1705.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1705.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="1705.0" y="1852.0" curvePoint="false"/>
 <arcpath id="005" x="1705.0" y="1906.0" curvePoint="false"/>
 <arcpath id="006" x="2825.0" y="2002.0" curvePoint="false"/>
 <arcpath id="007" x="2825.0" y="2056.0" curvePoint="false"/>
 <arcpath id="008" x="2825.0" y="2152.0" curvePoint="false"/>
 <arcpath id="009" x="2825.0" y="2206.0" curvePoint="false"/>
 <arcpath id="010" x="2825.0" y="2302.0" curvePoint="false"/>
 <arcpath id="011" x="2825.0" y="2356.0" curvePoint="false"/>
 <arcpath id="012" x="2825.0" y="2452.0" curvePoint="false"/>
 <arcpath id="013" x="2825.0" y="2506.0" curvePoint="false"/>
 <arcpath id="014" x="2825.0" y="2602.0" curvePoint="false"/>
 <arcpath id="015" x="2825.0" y="2656.0" curvePoint="false"/>
 <arcpath id="016" x="2825.0" y="2752.0" curvePoint="false"/>
 <arcpath id="017" x="2825.0" y="2806.0" curvePoint="false"/>
 <arcpath id="018" x="3325.0" y="2902.0" curvePoint="false"/>
 <arcpath id="019" x="3325.0" y="2956.0" curvePoint="false"/>
 <arcpath id="020" x="3325.0" y="3052.0" curvePoint="false"/>
 <arcpath id="021" x="3325.0" y="3106.0" curvePoint="false"/>
 <arcpath id="022" x="3565.0" y="3202.0" curvePoint="false"/>
 <arcpath id="023" x="3565.0" y="3256.0" curvePoint="false"/>
 <arcpath id="024" x="3565.0" y="3352.0" curvePoint="false"/>
 <arcpath id="025" x="3565.0" y="3406.0" curvePoint="false"/>
 <arcpath id="026" x="3565.0" y="3502.0" curvePoint="false"/>
 <arcpath id="027" x="3565.0" y="3556.0" curvePoint="false"/>
 <arcpath id="028" x="3565.0" y="3652.0" curvePoint="false"/>
 <arcpath id="029" x="3565.0" y="3706.0" curvePoint="false"/>
 <arcpath id="030" x="24227.0" y="3802.0" curvePoint="false"/>
 <arcpath id="031" x="24233.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_2 to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.DefendOnGoalLine_2" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24233.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="24233.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="24215.0" y="3952.0" curvePoint="false"/>
 <arcpath id="003" x="24215.0" y="4006.0" curvePoint="false"/>
 <arcpath id="004" x="25075.0" y="4102.0" curvePoint="false"/>
 <arcpath id="005" x="25075.0" y="4156.0" curvePoint="false"/>
 <arcpath id="006" x="25075.0" y="4252.0" curvePoint="false"/>
 <arcpath id="007" x="25075.0" y="4306.0" curvePoint="false"/>
 <arcpath id="008" x="25075.0" y="4402.0" curvePoint="false"/>
 <arcpath id="009" x="25075.0" y="4456.0" curvePoint="false"/>
 <arcpath id="010" x="25625.0" y="4552.0" curvePoint="false"/>
 <arcpath id="011" x="25625.0" y="4606.0" curvePoint="false"/>
 <arcpath id="012" x="25583.0" y="4702.0" curvePoint="false"/>
 <arcpath id="013" x="25583.0" y="4756.0" curvePoint="false"/>
 <arcpath id="014" x="25455.0" y="4852.0" curvePoint="false"/>
 <arcpath id="015" x="25455.0" y="4906.0" curvePoint="false"/>
 <arcpath id="016" x="25245.8" y="5002.0" curvePoint="false"/>
 <arcpath id="017" x="25253.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_2 to NOT_BallInPenaltyArea" source="Keeper.BallInterception.stop.DefendOnGoalLine_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24233.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="24227.0" y="3802.0" curvePoint="false"/>
 <arcpath id="002" x="3565.0" y="3706.0" curvePoint="false"/>
 <arcpath id="003" x="3565.0" y="3652.0" curvePoint="false"/>
 <arcpath id="004" x="3565.0" y="3556.0" curvePoint="false"/>
 <arcpath id="005" x="3565.0" y="3502.0" curvePoint="false"/>
 <arcpath id="006" x="3565.0" y="3406.0" curvePoint="false"/>
 <arcpath id="007" x="3565.0" y="3352.0" curvePoint="false"/>
 <arcpath id="008" x="3565.0" y="3256.0" curvePoint="false"/>
 <arcpath id="009" x="3565.0" y="3202.0" curvePoint="false"/>
 <arcpath id="010" x="3325.0" y="3106.0" curvePoint="false"/>
 <arcpath id="011" x="3325.0" y="3052.0" curvePoint="false"/>
 <arcpath id="012" x="3325.0" y="2956.0" curvePoint="false"/>
 <arcpath id="013" x="3325.0" y="2902.0" curvePoint="false"/>
 <arcpath id="014" x="2825.0" y="2806.0" curvePoint="false"/>
 <arcpath id="015" x="2825.0" y="2752.0" curvePoint="false"/>
 <arcpath id="016" x="2825.0" y="2656.0" curvePoint="false"/>
 <arcpath id="017" x="2825.0" y="2602.0" curvePoint="false"/>
 <arcpath id="018" x="2825.0" y="2506.0" curvePoint="false"/>
 <arcpath id="019" x="2825.0" y="2452.0" curvePoint="false"/>
 <arcpath id="020" x="2825.0" y="2356.0" curvePoint="false"/>
 <arcpath id="021" x="2825.0" y="2302.0" curvePoint="false"/>
 <arcpath id="022" x="2825.0" y="2206.0" curvePoint="false"/>
 <arcpath id="023" x="2825.0" y="2152.0" curvePoint="false"/>
 <arcpath id="024" x="2825.0" y="2056.0" curvePoint="false"/>
 <arcpath id="025" x="2825.0" y="2002.0" curvePoint="false"/>
 <arcpath id="026" x="1705.0" y="1906.0" curvePoint="false"/>
 <arcpath id="027" x="1705.0" y="1852.0" curvePoint="false"/>
 <arcpath id="028" x="1705.0" y="1756.0" curvePoint="false"/>
 <arcpath id="029" x="1705.0" y="1702.0" curvePoint="false"/>
 <arcpath id="030" x="8178.0" y="1606.0" curvePoint="false"/>
 <arcpath id="031" x="8190.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.begin to Keeper.BallInterception.when.BallInCloseGoal" source="Keeper.BallInterception.begin" target="Keeper.BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25833.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="25830.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="25993.0" y="1852.0" curvePoint="false"/>
 <arcpath id="003" x="25993.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to Keeper.BallInterception.when.BallInCloseGoal" source="BallInCloseGoal" target="Keeper.BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6783.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="6786.0" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="25990.0" y="1906.0" curvePoint="false"/>
 <arcpath id="003" x="25993.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInCloseGoal to Keeper.BallInterception.when.BallInCloseGoal.held" source="Keeper.BallInterception.when.BallInCloseGoal" target="Keeper.BallInterception.when.BallInCloseGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25993.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="25996.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="26095.0" y="2002.0" curvePoint="false"/>
 <arcpath id="003" x="26095.0" y="2056.0" curvePoint="false"/>
 <arcpath id="004" x="26330.0" y="2152.0" curvePoint="false"/>
 <arcpath id="005" x="26330.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInCloseGoal to BallInCloseGoal" source="Keeper.BallInterception.when.BallInCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25993.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="25990.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="6786.0" y="2002.0" curvePoint="false"/>
 <arcpath id="003" x="6783.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInCloseGoal.held to Keeper.BallInterception.start.GoTowardsTheBall" source="Keeper.BallInterception.when.BallInCloseGoal.held" target="Keeper.BallInterception.start.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26330.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="26330.0" y="2206.0" curvePoint="false"/>
 <arcpath id="002" x="26330.0" y="2302.0" curvePoint="false"/>
 <arcpath id="003" x="26330.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.GoTowardsTheBall to action.Keeper.GoTowardsTheBall" source="Keeper.BallInterception.start.GoTowardsTheBall" target="action.Keeper.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26330.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="26333.0" y="2356.0" curvePoint="false"/>
 <arcpath id="002" x="26555.0" y="2452.0" curvePoint="false"/>
 <arcpath id="003" x="26555.0" y="2506.0" curvePoint="false"/>
 <arcpath id="004" x="26878.0" y="2602.0" curvePoint="false"/>
 <arcpath id="005" x="26878.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.GoTowardsTheBall to Keeper.BallInterception.GoTowardsTheBall.running" source="Keeper.BallInterception.start.GoTowardsTheBall" target="Keeper.BallInterception.GoTowardsTheBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26330.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="26327.0" y="2356.0" curvePoint="false"/>
 <arcpath id="002" x="25675.0" y="2452.0" curvePoint="false"/>
 <arcpath id="003" x="25675.0" y="2506.0" curvePoint="false"/>
 <arcpath id="004" x="26083.0" y="2602.0" curvePoint="false"/>
 <arcpath id="005" x="26083.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.GoTowardsTheBall to Keeper.BallInterception.stop.GoTowardsTheBall" source="action.Keeper.GoTowardsTheBall" target="Keeper.BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26878.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="26881.0" y="2656.0" curvePoint="false"/>
 <arcpath id="002" x="26216.0" y="2752.0" curvePoint="false"/>
 <arcpath id="003" x="26213.0" y="2775.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.GoTowardsTheBall.running to Keeper.BallInterception.stop.GoTowardsTheBall" source="Keeper.BallInterception.GoTowardsTheBall.running" target="Keeper.BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26083.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="26083.0" y="2656.0" curvePoint="false"/>
 <arcpath id="002" x="26210.0" y="2752.0" curvePoint="false"/>
 <arcpath id="003" x="26213.0" y="2775.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.BallInterception.stop.GoTowardsTheBall" source="Keeper.GKClose2Ball" target="Keeper.BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6667.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6679.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="6679.0" y="3936.0" curvePoint="false"/>
 <arcpath id="003" x="26535.0" y="3936.0" curvePoint="false"/>
 <arcpath id="004" x="26535.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="26535.0" y="3802.0" curvePoint="false"/>
 <arcpath id="006" x="26552.0" y="3706.0" curvePoint="false"/>
 <arcpath id="007" x="26552.0" y="3652.0" curvePoint="false"/>
 <arcpath id="008" x="26583.0" y="3556.0" curvePoint="false"/>
 <arcpath id="009" x="26583.0" y="3502.0" curvePoint="false"/>
 <arcpath id="010" x="26611.0" y="3406.0" curvePoint="false"/>
 <arcpath id="011" x="26611.0" y="3352.0" curvePoint="false"/>
 <arcpath id="012" x="26155.0" y="3256.0" curvePoint="false"/>
 <arcpath id="013" x="26155.0" y="3202.0" curvePoint="false"/>
 <arcpath id="014" x="27108.0" y="3106.0" curvePoint="false"/>
 <arcpath id="015" x="27108.0" y="3052.0" curvePoint="false"/>
 <arcpath id="016" x="26783.0" y="2956.0" curvePoint="false"/>
 <arcpath id="017" x="26783.0" y="2902.0" curvePoint="false"/>
 <arcpath id="018" x="26216.0" y="2806.0" curvePoint="false"/>
 <arcpath id="019" x="26213.0" y="2775.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.GoTowardsTheBall to Keeper.BallInterception.after.GoTowardsTheBall" source="Keeper.BallInterception.stop.GoTowardsTheBall" target="Keeper.BallInterception.after.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26213.0" y="2775.0" curvePoint="false"/>
 <arcpath id="001" x="26210.0" y="2806.0" curvePoint="false"/>
 <arcpath id="002" x="25773.0" y="2902.0" curvePoint="false"/>
 <arcpath id="003" x="25773.0" y="2925.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.GoTowardsTheBall to Keeper.GKClose2Ball" source="Keeper.BallInterception.stop.GoTowardsTheBall" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26213.0" y="2775.0" curvePoint="false"/>
 <arcpath id="001" x="26216.0" y="2806.0" curvePoint="false"/>
 <arcpath id="002" x="26783.0" y="2902.0" curvePoint="false"/>
 <arcpath id="003" x="26783.0" y="2956.0" curvePoint="false"/>
 <arcpath id="004" x="27108.0" y="3052.0" curvePoint="false"/>
 <arcpath id="005" x="27108.0" y="3106.0" curvePoint="false"/>
 <arcpath id="006" x="26155.0" y="3202.0" curvePoint="false"/>
 <arcpath id="007" x="26155.0" y="3256.0" curvePoint="false"/>
 <arcpath id="008" x="26611.0" y="3352.0" curvePoint="false"/>
 <arcpath id="009" x="26611.0" y="3406.0" curvePoint="false"/>
 <arcpath id="010" x="26583.0" y="3502.0" curvePoint="false"/>
 <arcpath id="011" x="26583.0" y="3556.0" curvePoint="false"/>
 <arcpath id="012" x="26552.0" y="3652.0" curvePoint="false"/>
 <arcpath id="013" x="26552.0" y="3706.0" curvePoint="false"/>
 <arcpath id="014" x="26535.0" y="3802.0" curvePoint="false"/>
 <arcpath id="015" x="26535.0" y="3856.0" curvePoint="false"/>
 <arcpath id="016" x="26535.0" y="3936.0" curvePoint="false"/>
 <arcpath id="017" x="6679.0" y="3936.0" curvePoint="false"/>
 <arcpath id="018" x="6679.0" y="3952.0" curvePoint="false"/>
 <arcpath id="019" x="6667.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.after.GoTowardsTheBall to Keeper.BallInterception.start.CatchBall" source="Keeper.BallInterception.after.GoTowardsTheBall" target="Keeper.BallInterception.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25773.0" y="2925.0" curvePoint="false"/>
 <arcpath id="001" x="25773.0" y="2956.0" curvePoint="false"/>
 <arcpath id="002" x="25773.0" y="3052.0" curvePoint="false"/>
 <arcpath id="003" x="25773.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.CatchBall to action.Keeper.CatchBall" source="Keeper.BallInterception.start.CatchBall" target="action.Keeper.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25773.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="25776.0" y="3106.0" curvePoint="false"/>
 <arcpath id="002" x="25875.0" y="3202.0" curvePoint="false"/>
 <arcpath id="003" x="25875.0" y="3256.0" curvePoint="false"/>
 <arcpath id="004" x="26581.0" y="3352.0" curvePoint="false"/>
 <arcpath id="005" x="26581.0" y="3406.0" curvePoint="false"/>
 <arcpath id="006" x="26288.0" y="3502.0" curvePoint="false"/>
 <arcpath id="007" x="26288.0" y="3556.0" curvePoint="false"/>
 <arcpath id="008" x="25595.0" y="3652.0" curvePoint="false"/>
 <arcpath id="009" x="25595.0" y="3706.0" curvePoint="false"/>
 <arcpath id="010" x="25655.0" y="3802.0" curvePoint="false"/>
 <arcpath id="011" x="25655.0" y="3856.0" curvePoint="false"/>
 <arcpath id="012" x="25575.0" y="3952.0" curvePoint="false"/>
 <arcpath id="013" x="25575.0" y="4006.0" curvePoint="false"/>
 <arcpath id="014" x="26395.0" y="4102.0" curvePoint="false"/>
 <arcpath id="015" x="26398.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.CatchBall to Keeper.BallInterception.CatchBall.running" source="Keeper.BallInterception.start.CatchBall" target="Keeper.BallInterception.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25773.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="25770.0" y="3106.0" curvePoint="false"/>
 <arcpath id="002" x="25175.0" y="3202.0" curvePoint="false"/>
 <arcpath id="003" x="25175.0" y="3256.0" curvePoint="false"/>
 <arcpath id="004" x="25193.0" y="3352.0" curvePoint="false"/>
 <arcpath id="005" x="25193.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CatchBall to Keeper.BallInterception.stop.CatchBall" source="action.Keeper.CatchBall" target="Keeper.BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26398.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="26392.0" y="4156.0" curvePoint="false"/>
 <arcpath id="002" x="25319.0" y="4252.0" curvePoint="false"/>
 <arcpath id="003" x="25313.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.CatchBall.running to Keeper.BallInterception.stop.CatchBall" source="Keeper.BallInterception.CatchBall.running" target="Keeper.BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25193.0" y="3375.0" curvePoint="false"/>
 <arcpath id="001" x="25190.0" y="3406.0" curvePoint="false"/>
 <arcpath id="002" x="24315.0" y="3502.0" curvePoint="false"/>
 <arcpath id="003" x="24315.0" y="3556.0" curvePoint="false"/>
 <arcpath id="004" x="25041.0" y="3652.0" curvePoint="false"/>
 <arcpath id="005" x="25041.0" y="3706.0" curvePoint="false"/>
 <arcpath id="006" x="25332.0" y="3802.0" curvePoint="false"/>
 <arcpath id="007" x="25332.0" y="3856.0" curvePoint="false"/>
 <arcpath id="008" x="24595.0" y="3952.0" curvePoint="false"/>
 <arcpath id="009" x="24595.0" y="4006.0" curvePoint="false"/>
 <arcpath id="010" x="25275.0" y="4102.0" curvePoint="false"/>
 <arcpath id="011" x="25275.0" y="4156.0" curvePoint="false"/>
 <arcpath id="012" x="25313.0" y="4252.0" curvePoint="false"/>
 <arcpath id="013" x="25313.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Keeper.BallInterception.stop.CatchBall" source="Keeper.GKHasBall" target="Keeper.BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6163.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6157.857142857143" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="3405.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="3405.0" y="2656.0" curvePoint="false"/>
 <arcpath id="004" x="3405.0" y="2752.0" curvePoint="false"/>
 <arcpath id="005" x="3405.0" y="2806.0" curvePoint="false"/>
 <arcpath id="006" x="3665.0" y="2902.0" curvePoint="false"/>
 <arcpath id="007" x="3665.0" y="2956.0" curvePoint="false"/>
 <arcpath id="008" x="3665.0" y="3052.0" curvePoint="false"/>
 <arcpath id="009" x="3665.0" y="3106.0" curvePoint="false"/>
 <arcpath id="010" x="3905.0" y="3202.0" curvePoint="false"/>
 <arcpath id="011" x="3905.0" y="3256.0" curvePoint="false"/>
 <arcpath id="012" x="3905.0" y="3352.0" curvePoint="false"/>
 <arcpath id="013" x="3905.0" y="3406.0" curvePoint="false"/>
 <arcpath id="014" x="4645.0" y="3502.0" curvePoint="false"/>
 <arcpath id="015" x="4645.0" y="3556.0" curvePoint="false"/>
 <arcpath id="016" x="4925.0" y="3652.0" curvePoint="false"/>
 <arcpath id="017" x="4925.0" y="3706.0" curvePoint="false"/>
 <arcpath id="018" x="4925.0" y="3802.0" curvePoint="false"/>
 <arcpath id="019" x="4925.0" y="3856.0" curvePoint="false"/>
 <arcpath id="020" x="5161.0" y="3952.0" curvePoint="false"/>
 <arcpath id="021" x="5161.0" y="4006.0" curvePoint="false"/>
 <arcpath id="022" x="6150.0" y="4102.0" curvePoint="false"/>
 <arcpath id="023" x="6150.0" y="4156.0" curvePoint="false"/>
 <arcpath id="024" x="25307.0" y="4252.0" curvePoint="false"/>
 <arcpath id="025" x="25313.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.CatchBall to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.CatchBall" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25313.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="25313.0" y="4306.0" curvePoint="false"/>
 <arcpath id="002" x="25295.0" y="4402.0" curvePoint="false"/>
 <arcpath id="003" x="25295.0" y="4456.0" curvePoint="false"/>
 <arcpath id="004" x="25655.0" y="4552.0" curvePoint="false"/>
 <arcpath id="005" x="25655.0" y="4606.0" curvePoint="false"/>
 <arcpath id="006" x="25635.0" y="4702.0" curvePoint="false"/>
 <arcpath id="007" x="25635.0" y="4756.0" curvePoint="false"/>
 <arcpath id="008" x="25635.0" y="4852.0" curvePoint="false"/>
 <arcpath id="009" x="25635.0" y="4906.0" curvePoint="false"/>
 <arcpath id="010" x="25260.2" y="5002.0" curvePoint="false"/>
 <arcpath id="011" x="25253.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.CatchBall to Keeper.GKHasBall" source="Keeper.BallInterception.stop.CatchBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25313.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="25307.0" y="4252.0" curvePoint="false"/>
 <arcpath id="002" x="6150.0" y="4156.0" curvePoint="false"/>
 <arcpath id="003" x="6150.0" y="4102.0" curvePoint="false"/>
 <arcpath id="004" x="5161.0" y="4006.0" curvePoint="false"/>
 <arcpath id="005" x="5161.0" y="3952.0" curvePoint="false"/>
 <arcpath id="006" x="4925.0" y="3856.0" curvePoint="false"/>
 <arcpath id="007" x="4925.0" y="3802.0" curvePoint="false"/>
 <arcpath id="008" x="4925.0" y="3706.0" curvePoint="false"/>
 <arcpath id="009" x="4925.0" y="3652.0" curvePoint="false"/>
 <arcpath id="010" x="4645.0" y="3556.0" curvePoint="false"/>
 <arcpath id="011" x="4645.0" y="3502.0" curvePoint="false"/>
 <arcpath id="012" x="3905.0" y="3406.0" curvePoint="false"/>
 <arcpath id="013" x="3905.0" y="3352.0" curvePoint="false"/>
 <arcpath id="014" x="3905.0" y="3256.0" curvePoint="false"/>
 <arcpath id="015" x="3905.0" y="3202.0" curvePoint="false"/>
 <arcpath id="016" x="3665.0" y="3106.0" curvePoint="false"/>
 <arcpath id="017" x="3665.0" y="3052.0" curvePoint="false"/>
 <arcpath id="018" x="3665.0" y="2956.0" curvePoint="false"/>
 <arcpath id="019" x="3665.0" y="2902.0" curvePoint="false"/>
 <arcpath id="020" x="3405.0" y="2806.0" curvePoint="false"/>
 <arcpath id="021" x="3405.0" y="2752.0" curvePoint="false"/>
 <arcpath id="022" x="3405.0" y="2656.0" curvePoint="false"/>
 <arcpath id="023" x="3405.0" y="2602.0" curvePoint="false"/>
 <arcpath id="024" x="6157.857142857143" y="2506.0" curvePoint="false"/>
 <arcpath id="025" x="6163.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CatchBall to Keeper.BallInterception.stop.CatchBall_2" source="action.Keeper.CatchBall" target="Keeper.BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26398.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="26398.0" y="4156.0" curvePoint="false"/>
 <arcpath id="002" x="25633.0" y="4252.0" curvePoint="false"/>
 <arcpath id="003" x="25627.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.CatchBall.running to Keeper.BallInterception.stop.CatchBall_2" source="Keeper.BallInterception.CatchBall.running" target="Keeper.BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25193.0" y="3375.0" curvePoint="false"/>
 <arcpath id="001" x="25196.0" y="3406.0" curvePoint="false"/>
 <arcpath id="002" x="26003.0" y="3502.0" curvePoint="false"/>
 <arcpath id="003" x="26003.0" y="3556.0" curvePoint="false"/>
 <arcpath id="004" x="26003.0" y="3560.0" curvePoint="false"/>
 <arcpath id="005" x="25051.0" y="3560.0" curvePoint="false"/>
 <arcpath id="006" x="25051.0" y="3652.0" curvePoint="false"/>
 <arcpath id="007" x="25051.0" y="3706.0" curvePoint="false"/>
 <arcpath id="008" x="25342.0" y="3802.0" curvePoint="false"/>
 <arcpath id="009" x="25342.0" y="3856.0" curvePoint="false"/>
 <arcpath id="010" x="24895.0" y="3952.0" curvePoint="false"/>
 <arcpath id="011" x="24895.0" y="4006.0" curvePoint="false"/>
 <arcpath id="012" x="25435.0" y="4102.0" curvePoint="false"/>
 <arcpath id="013" x="25435.0" y="4156.0" curvePoint="false"/>
 <arcpath id="014" x="25627.0" y="4252.0" curvePoint="false"/>
 <arcpath id="015" x="25627.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.BallInterception.stop.CatchBall_2" source="NOT_Keeper.GKClose2Ball" target="Keeper.BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6848.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="6839.0" y="4006.0" curvePoint="false"/>
 <arcpath id="002" x="6607.0" y="4102.0" curvePoint="false"/>
 <arcpath id="003" x="6607.0" y="4156.0" curvePoint="false"/>
 <arcpath id="004" x="25621.0" y="4252.0" curvePoint="false"/>
 <arcpath id="005" x="25627.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.CatchBall_2 to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.CatchBall_2" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25627.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="25627.0" y="4306.0" curvePoint="false"/>
 <arcpath id="002" x="25415.0" y="4402.0" curvePoint="false"/>
 <arcpath id="003" x="25415.0" y="4456.0" curvePoint="false"/>
 <arcpath id="004" x="25715.0" y="4552.0" curvePoint="false"/>
 <arcpath id="005" x="25715.0" y="4606.0" curvePoint="false"/>
 <arcpath id="006" x="25715.0" y="4702.0" curvePoint="false"/>
 <arcpath id="007" x="25715.0" y="4756.0" curvePoint="false"/>
 <arcpath id="008" x="25715.0" y="4852.0" curvePoint="false"/>
 <arcpath id="009" x="25715.0" y="4906.0" curvePoint="false"/>
 <arcpath id="010" x="25265.0" y="5002.0" curvePoint="false"/>
 <arcpath id="011" x="25253.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.CatchBall_2 to NOT_Keeper.GKClose2Ball" source="Keeper.BallInterception.stop.CatchBall_2" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25627.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="25621.0" y="4252.0" curvePoint="false"/>
 <arcpath id="002" x="6607.0" y="4156.0" curvePoint="false"/>
 <arcpath id="003" x="6607.0" y="4102.0" curvePoint="false"/>
 <arcpath id="004" x="6839.0" y="4006.0" curvePoint="false"/>
 <arcpath id="005" x="6848.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.begin to Keeper.BallInterception.when.BallInOffGoal" source="Keeper.BallInterception.begin" target="Keeper.BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25833.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="25836.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="26653.0" y="1852.0" curvePoint="false"/>
 <arcpath id="003" x="26653.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to Keeper.BallInterception.when.BallInOffGoal" source="BallInOffGoal" target="Keeper.BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8123.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="8135.0" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="26650.0" y="1906.0" curvePoint="false"/>
 <arcpath id="003" x="26653.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInOffGoal to Keeper.BallInterception.when.BallInOffGoal.held" source="Keeper.BallInterception.when.BallInOffGoal" target="Keeper.BallInterception.when.BallInOffGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26653.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="26656.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="26055.0" y="2002.0" curvePoint="false"/>
 <arcpath id="003" x="26055.0" y="2056.0" curvePoint="false"/>
 <arcpath id="004" x="25953.0" y="2152.0" curvePoint="false"/>
 <arcpath id="005" x="25953.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInOffGoal to BallInOffGoal" source="Keeper.BallInterception.when.BallInOffGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26653.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="26650.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="8135.0" y="2002.0" curvePoint="false"/>
 <arcpath id="003" x="8123.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInOffGoal.held to Keeper.BallInterception.start.Go2HomePosition_2" source="Keeper.BallInterception.when.BallInOffGoal.held" target="Keeper.BallInterception.start.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25953.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="25953.0" y="2206.0" curvePoint="false"/>
 <arcpath id="002" x="25953.0" y="2302.0" curvePoint="false"/>
 <arcpath id="003" x="25953.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition_2 to action.Keeper.Go2HomePosition" source="Keeper.BallInterception.start.Go2HomePosition_2" target="action.Keeper.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25953.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="25950.0" y="2356.0" curvePoint="false"/>
 <arcpath id="002" x="25955.0" y="2452.0" curvePoint="false"/>
 <arcpath id="003" x="25955.0" y="2506.0" curvePoint="false"/>
 <arcpath id="004" x="26449.0" y="2602.0" curvePoint="false"/>
 <arcpath id="005" x="26449.0" y="2656.0" curvePoint="false"/>
 <arcpath id="006" x="26558.0" y="2752.0" curvePoint="false"/>
 <arcpath id="007" x="26558.0" y="2806.0" curvePoint="false"/>
 <arcpath id="008" x="26540.0" y="2902.0" curvePoint="false"/>
 <arcpath id="009" x="26540.0" y="2925.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition_2 to Keeper.BallInterception.Go2HomePosition.running_2" source="Keeper.BallInterception.start.Go2HomePosition_2" target="Keeper.BallInterception.Go2HomePosition.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25953.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="25956.0" y="2356.0" curvePoint="false"/>
 <arcpath id="002" x="26075.0" y="2452.0" curvePoint="false"/>
 <arcpath id="003" x="26075.0" y="2506.0" curvePoint="false"/>
 <arcpath id="004" x="26487.0" y="2602.0" curvePoint="false"/>
 <arcpath id="005" x="26487.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.Go2HomePosition to Keeper.BallInterception.stop.Go2HomePosition_2" source="action.Keeper.Go2HomePosition" target="Keeper.BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26540.0" y="2925.0" curvePoint="false"/>
 <arcpath id="001" x="26549.0" y="2956.0" curvePoint="false"/>
 <arcpath id="002" x="26753.0" y="3052.0" curvePoint="false"/>
 <arcpath id="003" x="26756.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.Go2HomePosition.running_2 to Keeper.BallInterception.stop.Go2HomePosition_2" source="Keeper.BallInterception.Go2HomePosition.running_2" target="Keeper.BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26487.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="26487.0" y="2656.0" curvePoint="false"/>
 <arcpath id="002" x="26578.0" y="2752.0" curvePoint="false"/>
 <arcpath id="003" x="26578.0" y="2806.0" curvePoint="false"/>
 <arcpath id="004" x="26773.0" y="2902.0" curvePoint="false"/>
 <arcpath id="005" x="26773.0" y="2956.0" curvePoint="false"/>
 <arcpath id="006" x="26759.0" y="3052.0" curvePoint="false"/>
 <arcpath id="007" x="26756.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.BallInterception.stop.Go2HomePosition_2" source="Keeper.GKInPosition" target="Keeper.BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6723.0" y="3225.0" curvePoint="false"/>
 <arcpath id="001" x="6732.0" y="3202.0" curvePoint="false"/>
 <arcpath id="002" x="26753.0" y="3106.0" curvePoint="false"/>
 <arcpath id="003" x="26756.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition_2 to Keeper.BallInterception.after.Go2HomePosition_2" source="Keeper.BallInterception.stop.Go2HomePosition_2" target="Keeper.BallInterception.after.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26756.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="26759.0" y="3106.0" curvePoint="false"/>
 <arcpath id="002" x="25355.0" y="3202.0" curvePoint="false"/>
 <arcpath id="003" x="25355.0" y="3256.0" curvePoint="false"/>
 <arcpath id="004" x="25891.0" y="3352.0" curvePoint="false"/>
 <arcpath id="005" x="25891.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition_2 to Keeper.GKInPosition" source="Keeper.BallInterception.stop.Go2HomePosition_2" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26756.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="26753.0" y="3106.0" curvePoint="false"/>
 <arcpath id="002" x="6732.0" y="3202.0" curvePoint="false"/>
 <arcpath id="003" x="6723.0" y="3225.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.after.Go2HomePosition_2 to Keeper.BallInterception.start.DefendOnGoalLine_3" source="Keeper.BallInterception.after.Go2HomePosition_2" target="Keeper.BallInterception.start.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25891.0" y="3375.0" curvePoint="false"/>
 <arcpath id="001" x="25891.0" y="3406.0" curvePoint="false"/>
 <arcpath id="002" x="25637.0" y="3502.0" curvePoint="false"/>
 <arcpath id="003" x="25637.0" y="3525.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_3 to action.Keeper.DefendOnGoalLine" source="Keeper.BallInterception.start.DefendOnGoalLine_3" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25637.0" y="3525.0" curvePoint="false"/>
 <arcpath id="001" x="25640.0" y="3556.0" curvePoint="false"/>
 <arcpath id="002" x="25960.0" y="3652.0" curvePoint="false"/>
 <arcpath id="003" x="25960.0" y="3675.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_3 to Keeper.BallInterception.DefendOnGoalLine.running_3" source="Keeper.BallInterception.start.DefendOnGoalLine_3" target="Keeper.BallInterception.DefendOnGoalLine.running_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25637.0" y="3525.0" curvePoint="false"/>
 <arcpath id="001" x="25634.0" y="3556.0" curvePoint="false"/>
 <arcpath id="002" x="24651.0" y="3652.0" curvePoint="false"/>
 <arcpath id="003" x="24651.0" y="3675.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.BallInterception.stop.DefendOnGoalLine_3" source="action.Keeper.DefendOnGoalLine" target="Keeper.BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25960.0" y="3675.0" curvePoint="false"/>
 <arcpath id="001" x="25968.0" y="3706.0" curvePoint="false"/>
 <arcpath id="002" x="24616.0" y="3802.0" curvePoint="false"/>
 <arcpath id="003" x="24610.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.DefendOnGoalLine.running_3 to Keeper.BallInterception.stop.DefendOnGoalLine_3" source="Keeper.BallInterception.DefendOnGoalLine.running_3" target="Keeper.BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24651.0" y="3675.0" curvePoint="false"/>
 <arcpath id="001" x="24651.0" y="3706.0" curvePoint="false"/>
 <arcpath id="002" x="24610.0" y="3802.0" curvePoint="false"/>
 <arcpath id="003" x="24610.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to Keeper.BallInterception.stop.DefendOnGoalLine_3" source="NOT_BallInOffGoal" target="Keeper.BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8262.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="8256.0" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="2905.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="2905.0" y="2206.0" curvePoint="false"/>
 <arcpath id="004" x="2905.0" y="2302.0" curvePoint="false"/>
 <arcpath id="005" x="2905.0" y="2356.0" curvePoint="false"/>
 <arcpath id="006" x="2905.0" y="2452.0" curvePoint="false"/>
 <arcpath id="007" x="2905.0" y="2506.0" curvePoint="false"/>
 <arcpath id="008" x="2905.0" y="2602.0" curvePoint="false"/>
 <arcpath id="009" x="2905.0" y="2656.0" curvePoint="false"/>
 <arcpath id="010" x="2905.0" y="2752.0" curvePoint="false"/>
 <arcpath id="011" x="2905.0" y="2806.0" curvePoint="false"/>
 <arcpath id="012" x="3405.0" y="2902.0" curvePoint="false"/>
 <arcpath id="013" x="3405.0" y="2956.0" curvePoint="false"/>
 <arcpath id="014" x="3405.0" y="3052.0" curvePoint="false"/>
 <arcpath id="015" x="3405.0" y="3106.0" curvePoint="false"/>
 <arcpath id="016" x="3645.0" y="3202.0" curvePoint="false"/>
 <arcpath id="017" x="3645.0" y="3256.0" curvePoint="false"/>
 <arcpath id="018" x="3645.0" y="3352.0" curvePoint="false"/>
 <arcpath id="019" x="3645.0" y="3406.0" curvePoint="false"/>
 <arcpath id="020" x="3645.0" y="3502.0" curvePoint="false"/>
 <arcpath id="021" x="3645.0" y="3556.0" curvePoint="false"/>
 <arcpath id="022" x="4605.0" y="3652.0" curvePoint="false"/>
 <arcpath id="023" x="4605.0" y="3706.0" curvePoint="false"/>
 <arcpath id="024" x="24604.0" y="3802.0" curvePoint="false"/>
 <arcpath id="025" x="24610.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_3 to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.DefendOnGoalLine_3" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24610.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="24610.0" y="3856.0" curvePoint="false"/>
 <arcpath id="002" x="24315.0" y="3952.0" curvePoint="false"/>
 <arcpath id="003" x="24315.0" y="4006.0" curvePoint="false"/>
 <arcpath id="004" x="25135.0" y="4102.0" curvePoint="false"/>
 <arcpath id="005" x="25135.0" y="4156.0" curvePoint="false"/>
 <arcpath id="006" x="25135.0" y="4252.0" curvePoint="false"/>
 <arcpath id="007" x="25135.0" y="4306.0" curvePoint="false"/>
 <arcpath id="008" x="25135.0" y="4402.0" curvePoint="false"/>
 <arcpath id="009" x="25135.0" y="4456.0" curvePoint="false"/>
 <arcpath id="010" x="25635.0" y="4552.0" curvePoint="false"/>
 <arcpath id="011" x="25635.0" y="4606.0" curvePoint="false"/>
 <arcpath id="012" x="25593.0" y="4702.0" curvePoint="false"/>
 <arcpath id="013" x="25593.0" y="4756.0" curvePoint="false"/>
 <arcpath id="014" x="25515.0" y="4852.0" curvePoint="false"/>
 <arcpath id="015" x="25515.0" y="4906.0" curvePoint="false"/>
 <arcpath id="016" x="25250.6" y="5002.0" curvePoint="false"/>
 <arcpath id="017" x="25253.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_3 to NOT_BallInOffGoal" source="Keeper.BallInterception.stop.DefendOnGoalLine_3" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24610.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="24604.0" y="3802.0" curvePoint="false"/>
 <arcpath id="002" x="4605.0" y="3706.0" curvePoint="false"/>
 <arcpath id="003" x="4605.0" y="3652.0" curvePoint="false"/>
 <arcpath id="004" x="3645.0" y="3556.0" curvePoint="false"/>
 <arcpath id="005" x="3645.0" y="3502.0" curvePoint="false"/>
 <arcpath id="006" x="3645.0" y="3406.0" curvePoint="false"/>
 <arcpath id="007" x="3645.0" y="3352.0" curvePoint="false"/>
 <arcpath id="008" x="3645.0" y="3256.0" curvePoint="false"/>
 <arcpath id="009" x="3645.0" y="3202.0" curvePoint="false"/>
 <arcpath id="010" x="3405.0" y="3106.0" curvePoint="false"/>
 <arcpath id="011" x="3405.0" y="3052.0" curvePoint="false"/>
 <arcpath id="012" x="3405.0" y="2956.0" curvePoint="false"/>
 <arcpath id="013" x="3405.0" y="2902.0" curvePoint="false"/>
 <arcpath id="014" x="2905.0" y="2806.0" curvePoint="false"/>
 <arcpath id="015" x="2905.0" y="2752.0" curvePoint="false"/>
 <arcpath id="016" x="2905.0" y="2656.0" curvePoint="false"/>
 <arcpath id="017" x="2905.0" y="2602.0" curvePoint="false"/>
 <arcpath id="018" x="2905.0" y="2506.0" curvePoint="false"/>
 <arcpath id="019" x="2905.0" y="2452.0" curvePoint="false"/>
 <arcpath id="020" x="2905.0" y="2356.0" curvePoint="false"/>
 <arcpath id="021" x="2905.0" y="2302.0" curvePoint="false"/>
 <arcpath id="022" x="2905.0" y="2206.0" curvePoint="false"/>
 <arcpath id="023" x="2905.0" y="2152.0" curvePoint="false"/>
 <arcpath id="024" x="8256.0" y="2056.0" curvePoint="false"/>
 <arcpath id="025" x="8262.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.loop to Keeper.BallInterception.loop.exit" source="Keeper.BallInterception.loop" target="Keeper.BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25253.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="25250.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="24456.0" y="5152.0" curvePoint="false"/>
 <arcpath id="003" x="24453.0" y="5175.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Keeper.BallInterception.loop.exit" source="Keeper.GKHasBall" target="Keeper.BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6163.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6151.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="2445.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="2445.0" y="2656.0" curvePoint="false"/>
 <arcpath id="004" x="2445.0" y="2752.0" curvePoint="false"/>
 <arcpath id="005" x="2445.0" y="2806.0" curvePoint="false"/>
 <arcpath id="006" x="2445.0" y="2902.0" curvePoint="false"/>
 <arcpath id="007" x="2445.0" y="2956.0" curvePoint="false"/>
 <arcpath id="008" x="2205.0" y="3052.0" curvePoint="false"/>
 <arcpath id="009" x="2205.0" y="3106.0" curvePoint="false"/>
 <arcpath id="010" x="2205.0" y="3202.0" curvePoint="false"/>
 <arcpath id="011" x="2205.0" y="3256.0" curvePoint="false"/>
 <arcpath id="012" x="2205.0" y="3352.0" curvePoint="false"/>
 <arcpath id="013" x="2205.0" y="3406.0" curvePoint="false"/>
 <arcpath id="014" x="2205.0" y="3502.0" curvePoint="false"/>
 <arcpath id="015" x="2205.0" y="3556.0" curvePoint="false"/>
 <arcpath id="016" x="2205.0" y="3652.0" curvePoint="false"/>
 <arcpath id="017" x="2205.0" y="3706.0" curvePoint="false"/>
 <arcpath id="018" x="2205.0" y="3802.0" curvePoint="false"/>
 <arcpath id="019" x="2205.0" y="3856.0" curvePoint="false"/>
 <arcpath id="020" x="2205.0" y="3952.0" curvePoint="false"/>
 <arcpath id="021" x="2205.0" y="4006.0" curvePoint="false"/>
 <arcpath id="022" x="2205.0" y="4102.0" curvePoint="false"/>
 <arcpath id="023" x="2205.0" y="4156.0" curvePoint="false"/>
 <arcpath id="024" x="2205.0" y="4252.0" curvePoint="false"/>
 <arcpath id="025" x="2205.0" y="4306.0" curvePoint="false"/>
 <arcpath id="026" x="2205.0" y="4402.0" curvePoint="false"/>
 <arcpath id="027" x="2205.0" y="4456.0" curvePoint="false"/>
 <arcpath id="028" x="2205.0" y="4552.0" curvePoint="false"/>
 <arcpath id="029" x="2205.0" y="4606.0" curvePoint="false"/>
 <arcpath id="030" x="2205.0" y="4702.0" curvePoint="false"/>
 <arcpath id="031" x="2205.0" y="4756.0" curvePoint="false"/>
 <arcpath id="032" x="2205.0" y="4852.0" curvePoint="false"/>
 <arcpath id="033" x="2205.0" y="4906.0" curvePoint="false"/>
 <arcpath id="034" x="2205.0" y="5002.0" curvePoint="false"/>
 <arcpath id="035" x="2205.0" y="5056.0" curvePoint="false"/>
 <arcpath id="036" x="24450.0" y="5152.0" curvePoint="false"/>
 <arcpath id="037" x="24453.0" y="5175.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.loop.exit to Keeper.BallInterception.end" source="Keeper.BallInterception.loop.exit" target="Keeper.BallInterception.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24453.0" y="5175.0" curvePoint="false"/>
 <arcpath id="001" x="24453.0" y="5206.0" curvePoint="false"/>
 <arcpath id="002" x="24453.0" y="5302.0" curvePoint="false"/>
 <arcpath id="003" x="24453.0" y="5325.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.loop.exit to Keeper.GKHasBall" source="Keeper.BallInterception.loop.exit" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24453.0" y="5175.0" curvePoint="false"/>
 <arcpath id="001" x="24450.0" y="5152.0" curvePoint="false"/>
 <arcpath id="002" x="2205.0" y="5056.0" curvePoint="false"/>
 <arcpath id="003" x="2205.0" y="5002.0" curvePoint="false"/>
 <arcpath id="004" x="2205.0" y="4906.0" curvePoint="false"/>
 <arcpath id="005" x="2205.0" y="4852.0" curvePoint="false"/>
 <arcpath id="006" x="2205.0" y="4756.0" curvePoint="false"/>
 <arcpath id="007" x="2205.0" y="4702.0" curvePoint="false"/>
 <arcpath id="008" x="2205.0" y="4606.0" curvePoint="false"/>
 <arcpath id="009" x="2205.0" y="4552.0" curvePoint="false"/>
 <arcpath id="010" x="2205.0" y="4456.0" curvePoint="false"/>
 <arcpath id="011" x="2205.0" y="4402.0" curvePoint="false"/>
 <arcpath id="012" x="2205.0" y="4306.0" curvePoint="false"/>
 <arcpath id="013" x="2205.0" y="4252.0" curvePoint="false"/>
 <arcpath id="014" x="2205.0" y="4156.0" curvePoint="false"/>
 <arcpath id="015" x="2205.0" y="4102.0" curvePoint="false"/>
 <arcpath id="016" x="2205.0" y="4006.0" curvePoint="false"/>
 <arcpath id="017" x="2205.0" y="3952.0" curvePoint="false"/>
 <arcpath id="018" x="2205.0" y="3856.0" curvePoint="false"/>
 <arcpath id="019" x="2205.0" y="3802.0" curvePoint="false"/>
 <arcpath id="020" x="2205.0" y="3706.0" curvePoint="false"/>
 <arcpath id="021" x="2205.0" y="3652.0" curvePoint="false"/>
 <arcpath id="022" x="2205.0" y="3556.0" curvePoint="false"/>
 <arcpath id="023" x="2205.0" y="3502.0" curvePoint="false"/>
 <arcpath id="024" x="2205.0" y="3406.0" curvePoint="false"/>
 <arcpath id="025" x="2205.0" y="3352.0" curvePoint="false"/>
 <arcpath id="026" x="2205.0" y="3256.0" curvePoint="false"/>
 <arcpath id="027" x="2205.0" y="3202.0" curvePoint="false"/>
 <arcpath id="028" x="2205.0" y="3106.0" curvePoint="false"/>
 <arcpath id="029" x="2205.0" y="3052.0" curvePoint="false"/>
 <arcpath id="030" x="2445.0" y="2956.0" curvePoint="false"/>
 <arcpath id="031" x="2445.0" y="2902.0" curvePoint="false"/>
 <arcpath id="032" x="2445.0" y="2806.0" curvePoint="false"/>
 <arcpath id="033" x="2445.0" y="2752.0" curvePoint="false"/>
 <arcpath id="034" x="2445.0" y="2656.0" curvePoint="false"/>
 <arcpath id="035" x="2445.0" y="2602.0" curvePoint="false"/>
 <arcpath id="036" x="6151.0" y="2506.0" curvePoint="false"/>
 <arcpath id="037" x="6163.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.loop to Keeper.BallInterception.loop.again" source="Keeper.BallInterception.loop" target="Keeper.BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25253.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="25256.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="25413.0" y="5152.0" curvePoint="false"/>
 <arcpath id="003" x="25413.0" y="5175.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.BallInterception.loop.again" source="NOT_Keeper.GKHasBall" target="Keeper.BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6315.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="8705.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="8705.0" y="2656.0" curvePoint="false"/>
 <arcpath id="004" x="8705.0" y="2752.0" curvePoint="false"/>
 <arcpath id="005" x="8705.0" y="2806.0" curvePoint="false"/>
 <arcpath id="006" x="8705.0" y="2902.0" curvePoint="false"/>
 <arcpath id="007" x="8705.0" y="2956.0" curvePoint="false"/>
 <arcpath id="008" x="8705.0" y="3052.0" curvePoint="false"/>
 <arcpath id="009" x="8705.0" y="3106.0" curvePoint="false"/>
 <arcpath id="010" x="8705.0" y="3202.0" curvePoint="false"/>
 <arcpath id="011" x="8705.0" y="3256.0" curvePoint="false"/>
 <arcpath id="012" x="8705.0" y="3352.0" curvePoint="false"/>
 <arcpath id="013" x="8705.0" y="3406.0" curvePoint="false"/>
 <arcpath id="014" x="8705.0" y="3502.0" curvePoint="false"/>
 <arcpath id="015" x="8705.0" y="3556.0" curvePoint="false"/>
 <arcpath id="016" x="8705.0" y="3652.0" curvePoint="false"/>
 <arcpath id="017" x="8705.0" y="3706.0" curvePoint="false"/>
 <arcpath id="018" x="8705.0" y="3802.0" curvePoint="false"/>
 <arcpath id="019" x="8705.0" y="3856.0" curvePoint="false"/>
 <arcpath id="020" x="8705.0" y="3952.0" curvePoint="false"/>
 <arcpath id="021" x="8705.0" y="4006.0" curvePoint="false"/>
 <arcpath id="022" x="7589.0" y="4102.0" curvePoint="false"/>
 <arcpath id="023" x="7589.0" y="4156.0" curvePoint="false"/>
 <arcpath id="024" x="6645.0" y="4252.0" curvePoint="false"/>
 <arcpath id="025" x="6645.0" y="4306.0" curvePoint="false"/>
 <arcpath id="026" x="6645.0" y="4402.0" curvePoint="false"/>
 <arcpath id="027" x="6645.0" y="4456.0" curvePoint="false"/>
 <arcpath id="028" x="6205.0" y="4552.0" curvePoint="false"/>
 <arcpath id="029" x="6205.0" y="4606.0" curvePoint="false"/>
 <arcpath id="030" x="6205.0" y="4702.0" curvePoint="false"/>
 <arcpath id="031" x="6205.0" y="4756.0" curvePoint="false"/>
 <arcpath id="032" x="6205.0" y="4852.0" curvePoint="false"/>
 <arcpath id="033" x="6205.0" y="4906.0" curvePoint="false"/>
 <arcpath id="034" x="6205.0" y="5002.0" curvePoint="false"/>
 <arcpath id="035" x="6205.0" y="5056.0" curvePoint="false"/>
 <arcpath id="036" x="25407.0" y="5152.0" curvePoint="false"/>
 <arcpath id="037" x="25413.0" y="5175.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.loop.again to Keeper.BallInterception.begin" source="Keeper.BallInterception.loop.again" target="Keeper.BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25413.0" y="5175.0" curvePoint="false"/>
 <arcpath id="001" x="25419.0" y="5152.0" curvePoint="false"/>
 <arcpath id="002" x="31195.0" y="5056.0" curvePoint="false"/>
 <arcpath id="003" x="31195.0" y="5002.0" curvePoint="false"/>
 <arcpath id="004" x="31195.0" y="4906.0" curvePoint="false"/>
 <arcpath id="005" x="31195.0" y="4852.0" curvePoint="false"/>
 <arcpath id="006" x="31195.0" y="4756.0" curvePoint="false"/>
 <arcpath id="007" x="31195.0" y="4702.0" curvePoint="false"/>
 <arcpath id="008" x="31195.0" y="4606.0" curvePoint="false"/>
 <arcpath id="009" x="31195.0" y="4552.0" curvePoint="false"/>
 <arcpath id="010" x="31195.0" y="4456.0" curvePoint="false"/>
 <arcpath id="011" x="31195.0" y="4402.0" curvePoint="false"/>
 <arcpath id="012" x="31195.0" y="4306.0" curvePoint="false"/>
 <arcpath id="013" x="31195.0" y="4252.0" curvePoint="false"/>
 <arcpath id="014" x="31195.0" y="4156.0" curvePoint="false"/>
 <arcpath id="015" x="31195.0" y="4102.0" curvePoint="false"/>
 <arcpath id="016" x="31195.0" y="4006.0" curvePoint="false"/>
 <arcpath id="017" x="31195.0" y="3952.0" curvePoint="false"/>
 <arcpath id="018" x="31195.0" y="3856.0" curvePoint="false"/>
 <arcpath id="019" x="31195.0" y="3802.0" curvePoint="false"/>
 <arcpath id="020" x="31195.0" y="3706.0" curvePoint="false"/>
 <arcpath id="021" x="31195.0" y="3652.0" curvePoint="false"/>
 <arcpath id="022" x="31195.0" y="3556.0" curvePoint="false"/>
 <arcpath id="023" x="31195.0" y="3502.0" curvePoint="false"/>
 <arcpath id="024" x="31195.0" y="3406.0" curvePoint="false"/>
 <arcpath id="025" x="31195.0" y="3352.0" curvePoint="false"/>
 <arcpath id="026" x="31195.0" y="3256.0" curvePoint="false"/>
 <arcpath id="027" x="31195.0" y="3202.0" curvePoint="false"/>
 <arcpath id="028" x="31195.0" y="3106.0" curvePoint="false"/>
 <arcpath id="029" x="31195.0" y="3052.0" curvePoint="false"/>
 <arcpath id="030" x="31195.0" y="2956.0" curvePoint="false"/>
 <arcpath id="031" x="31195.0" y="2902.0" curvePoint="false"/>
 <arcpath id="032" x="31195.0" y="2806.0" curvePoint="false"/>
 <arcpath id="033" x="31195.0" y="2752.0" curvePoint="false"/>
 <arcpath id="034" x="31195.0" y="2656.0" curvePoint="false"/>
 <arcpath id="035" x="31195.0" y="2602.0" curvePoint="false"/>
 <arcpath id="036" x="31195.0" y="2506.0" curvePoint="false"/>
 <arcpath id="037" x="31195.0" y="2452.0" curvePoint="false"/>
 <arcpath id="038" x="31195.0" y="2356.0" curvePoint="false"/>
 <arcpath id="039" x="31195.0" y="2302.0" curvePoint="false"/>
 <arcpath id="040" x="31195.0" y="2206.0" curvePoint="false"/>
 <arcpath id="041" x="31195.0" y="2152.0" curvePoint="false"/>
 <arcpath id="042" x="31195.0" y="2056.0" curvePoint="false"/>
 <arcpath id="043" x="31195.0" y="2002.0" curvePoint="false"/>
 <arcpath id="044" x="31195.0" y="1906.0" curvePoint="false"/>
 <arcpath id="045" x="31195.0" y="1852.0" curvePoint="false"/>
 <arcpath id="046" x="25842.0" y="1756.0" curvePoint="false"/>
 <arcpath id="047" x="25833.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.loop.again to NOT_Keeper.GKHasBall" source="Keeper.BallInterception.loop.again" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25413.0" y="5175.0" curvePoint="false"/>
 <arcpath id="001" x="25407.0" y="5152.0" curvePoint="false"/>
 <arcpath id="002" x="6205.0" y="5056.0" curvePoint="false"/>
 <arcpath id="003" x="6205.0" y="5002.0" curvePoint="false"/>
 <arcpath id="004" x="6205.0" y="4906.0" curvePoint="false"/>
 <arcpath id="005" x="6205.0" y="4852.0" curvePoint="false"/>
 <arcpath id="006" x="6205.0" y="4756.0" curvePoint="false"/>
 <arcpath id="007" x="6205.0" y="4702.0" curvePoint="false"/>
 <arcpath id="008" x="6205.0" y="4606.0" curvePoint="false"/>
 <arcpath id="009" x="6205.0" y="4552.0" curvePoint="false"/>
 <arcpath id="010" x="6645.0" y="4456.0" curvePoint="false"/>
 <arcpath id="011" x="6645.0" y="4402.0" curvePoint="false"/>
 <arcpath id="012" x="6645.0" y="4306.0" curvePoint="false"/>
 <arcpath id="013" x="6645.0" y="4252.0" curvePoint="false"/>
 <arcpath id="014" x="7589.0" y="4156.0" curvePoint="false"/>
 <arcpath id="015" x="7589.0" y="4102.0" curvePoint="false"/>
 <arcpath id="016" x="8705.0" y="4006.0" curvePoint="false"/>
 <arcpath id="017" x="8705.0" y="3952.0" curvePoint="false"/>
 <arcpath id="018" x="8705.0" y="3856.0" curvePoint="false"/>
 <arcpath id="019" x="8705.0" y="3802.0" curvePoint="false"/>
 <arcpath id="020" x="8705.0" y="3706.0" curvePoint="false"/>
 <arcpath id="021" x="8705.0" y="3652.0" curvePoint="false"/>
 <arcpath id="022" x="8705.0" y="3556.0" curvePoint="false"/>
 <arcpath id="023" x="8705.0" y="3502.0" curvePoint="false"/>
 <arcpath id="024" x="8705.0" y="3406.0" curvePoint="false"/>
 <arcpath id="025" x="8705.0" y="3352.0" curvePoint="false"/>
 <arcpath id="026" x="8705.0" y="3256.0" curvePoint="false"/>
 <arcpath id="027" x="8705.0" y="3202.0" curvePoint="false"/>
 <arcpath id="028" x="8705.0" y="3106.0" curvePoint="false"/>
 <arcpath id="029" x="8705.0" y="3052.0" curvePoint="false"/>
 <arcpath id="030" x="8705.0" y="2956.0" curvePoint="false"/>
 <arcpath id="031" x="8705.0" y="2902.0" curvePoint="false"/>
 <arcpath id="032" x="8705.0" y="2806.0" curvePoint="false"/>
 <arcpath id="033" x="8705.0" y="2752.0" curvePoint="false"/>
 <arcpath id="034" x="8705.0" y="2656.0" curvePoint="false"/>
 <arcpath id="035" x="8705.0" y="2602.0" curvePoint="false"/>
 <arcpath id="036" x="6315.0" y="2506.0" curvePoint="false"/>
 <arcpath id="037" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.end to Keeper.BallInterception.finish" source="Keeper.BallInterception.end" target="Keeper.BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24453.0" y="5325.0" curvePoint="false"/>
 <arcpath id="001" x="24453.0" y="5356.0" curvePoint="false"/>
 <arcpath id="002" x="24450.0" y="5452.0" curvePoint="false"/>
 <arcpath id="003" x="24453.0" y="5475.0" curvePoint="false"/>
</arc>
<arc id="task.Keeper.BallInterception to Keeper.BallInterception.finish" source="task.Keeper.BallInterception" target="Keeper.BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="21173.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="21173.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="21155.0" y="1852.0" curvePoint="false"/>
 <arcpath id="003" x="21155.0" y="1906.0" curvePoint="false"/>
 <arcpath id="004" x="22215.0" y="2002.0" curvePoint="false"/>
 <arcpath id="005" x="22215.0" y="2056.0" curvePoint="false"/>
 <arcpath id="006" x="22215.0" y="2152.0" curvePoint="false"/>
 <arcpath id="007" x="22215.0" y="2206.0" curvePoint="false"/>
 <arcpath id="008" x="22215.0" y="2302.0" curvePoint="false"/>
 <arcpath id="009" x="22215.0" y="2356.0" curvePoint="false"/>
 <arcpath id="010" x="22215.0" y="2452.0" curvePoint="false"/>
 <arcpath id="011" x="22215.0" y="2506.0" curvePoint="false"/>
 <arcpath id="012" x="22215.0" y="2602.0" curvePoint="false"/>
 <arcpath id="013" x="22215.0" y="2656.0" curvePoint="false"/>
 <arcpath id="014" x="22215.0" y="2752.0" curvePoint="false"/>
 <arcpath id="015" x="22215.0" y="2806.0" curvePoint="false"/>
 <arcpath id="016" x="22215.0" y="2902.0" curvePoint="false"/>
 <arcpath id="017" x="22215.0" y="2956.0" curvePoint="false"/>
 <arcpath id="018" x="22010.0" y="3052.0" curvePoint="false"/>
 <arcpath id="019" x="22010.0" y="3106.0" curvePoint="false"/>
 <arcpath id="020" x="21975.0" y="3202.0" curvePoint="false"/>
 <arcpath id="021" x="21975.0" y="3256.0" curvePoint="false"/>
 <arcpath id="022" x="21975.0" y="3352.0" curvePoint="false"/>
 <arcpath id="023" x="21975.0" y="3406.0" curvePoint="false"/>
 <arcpath id="024" x="21975.0" y="3502.0" curvePoint="false"/>
 <arcpath id="025" x="21975.0" y="3556.0" curvePoint="false"/>
 <arcpath id="026" x="21975.0" y="3652.0" curvePoint="false"/>
 <arcpath id="027" x="21975.0" y="3706.0" curvePoint="false"/>
 <arcpath id="028" x="22004.0" y="3802.0" curvePoint="false"/>
 <arcpath id="029" x="22004.0" y="3856.0" curvePoint="false"/>
 <arcpath id="030" x="21975.0" y="3952.0" curvePoint="false"/>
 <arcpath id="031" x="21975.0" y="4006.0" curvePoint="false"/>
 <arcpath id="032" x="21975.0" y="4102.0" curvePoint="false"/>
 <arcpath id="033" x="21975.0" y="4156.0" curvePoint="false"/>
 <arcpath id="034" x="21975.0" y="4252.0" curvePoint="false"/>
 <arcpath id="035" x="21975.0" y="4306.0" curvePoint="false"/>
 <arcpath id="036" x="21975.0" y="4402.0" curvePoint="false"/>
 <arcpath id="037" x="21975.0" y="4456.0" curvePoint="false"/>
 <arcpath id="038" x="21975.0" y="4552.0" curvePoint="false"/>
 <arcpath id="039" x="21975.0" y="4606.0" curvePoint="false"/>
 <arcpath id="040" x="21975.0" y="4702.0" curvePoint="false"/>
 <arcpath id="041" x="21975.0" y="4756.0" curvePoint="false"/>
 <arcpath id="042" x="21975.0" y="4852.0" curvePoint="false"/>
 <arcpath id="043" x="21975.0" y="4906.0" curvePoint="false"/>
 <arcpath id="044" x="21975.0" y="5002.0" curvePoint="false"/>
 <arcpath id="045" x="21975.0" y="5056.0" curvePoint="false"/>
 <arcpath id="046" x="24714.0" y="5152.0" curvePoint="false"/>
 <arcpath id="047" x="24714.0" y="5206.0" curvePoint="false"/>
 <arcpath id="048" x="24672.0" y="5302.0" curvePoint="false"/>
 <arcpath id="049" x="24672.0" y="5356.0" curvePoint="false"/>
 <arcpath id="050" x="24456.0" y="5452.0" curvePoint="false"/>
 <arcpath id="051" x="24453.0" y="5475.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.finish to Keeper.GKDefend.end" source="Keeper.BallInterception.finish" target="Keeper.GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24453.0" y="5475.0" curvePoint="false"/>
 <arcpath id="001" x="24453.0" y="5506.0" curvePoint="false"/>
 <arcpath id="002" x="24450.0" y="5602.0" curvePoint="false"/>
 <arcpath id="003" x="24453.0" y="5625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.begin to Keeper.GKDefend.when.NOT_GKSeeBall" source="Keeper.GKDefend.begin" target="Keeper.GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25931.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="25934.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="26161.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="26161.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKSeeBall to Keeper.GKDefend.when.NOT_GKSeeBall" source="NOT_Keeper.GKSeeBall" target="Keeper.GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9263.0" y="3975.0" curvePoint="false"/>
 <arcpath id="001" x="9266.0" y="3952.0" curvePoint="false"/>
 <arcpath id="002" x="9266.0" y="3948.0" curvePoint="false"/>
 <arcpath id="003" x="28935.0" y="3948.0" curvePoint="false"/>
 <arcpath id="004" x="28935.0" y="3856.0" curvePoint="false"/>
 <arcpath id="005" x="28935.0" y="3802.0" curvePoint="false"/>
 <arcpath id="006" x="28935.0" y="3706.0" curvePoint="false"/>
 <arcpath id="007" x="28935.0" y="3652.0" curvePoint="false"/>
 <arcpath id="008" x="28935.0" y="3556.0" curvePoint="false"/>
 <arcpath id="009" x="28935.0" y="3502.0" curvePoint="false"/>
 <arcpath id="010" x="28935.0" y="3406.0" curvePoint="false"/>
 <arcpath id="011" x="28935.0" y="3352.0" curvePoint="false"/>
 <arcpath id="012" x="28935.0" y="3256.0" curvePoint="false"/>
 <arcpath id="013" x="28935.0" y="3202.0" curvePoint="false"/>
 <arcpath id="014" x="28935.0" y="3106.0" curvePoint="false"/>
 <arcpath id="015" x="28935.0" y="3052.0" curvePoint="false"/>
 <arcpath id="016" x="28935.0" y="2956.0" curvePoint="false"/>
 <arcpath id="017" x="28935.0" y="2902.0" curvePoint="false"/>
 <arcpath id="018" x="28935.0" y="2806.0" curvePoint="false"/>
 <arcpath id="019" x="28935.0" y="2752.0" curvePoint="false"/>
 <arcpath id="020" x="28975.0" y="2656.0" curvePoint="false"/>
 <arcpath id="021" x="28975.0" y="2602.0" curvePoint="false"/>
 <arcpath id="022" x="29895.0" y="2506.0" curvePoint="false"/>
 <arcpath id="023" x="29895.0" y="2452.0" curvePoint="false"/>
 <arcpath id="024" x="29895.0" y="2356.0" curvePoint="false"/>
 <arcpath id="025" x="29895.0" y="2302.0" curvePoint="false"/>
 <arcpath id="026" x="29895.0" y="2206.0" curvePoint="false"/>
 <arcpath id="027" x="29895.0" y="2152.0" curvePoint="false"/>
 <arcpath id="028" x="29895.0" y="2056.0" curvePoint="false"/>
 <arcpath id="029" x="29895.0" y="2002.0" curvePoint="false"/>
 <arcpath id="030" x="31175.0" y="1906.0" curvePoint="false"/>
 <arcpath id="031" x="31175.0" y="1852.0" curvePoint="false"/>
 <arcpath id="032" x="31175.0" y="1756.0" curvePoint="false"/>
 <arcpath id="033" x="31175.0" y="1702.0" curvePoint="false"/>
 <arcpath id="034" x="31175.0" y="1606.0" curvePoint="false"/>
 <arcpath id="035" x="31175.0" y="1552.0" curvePoint="false"/>
 <arcpath id="036" x="31175.0" y="1456.0" curvePoint="false"/>
 <arcpath id="037" x="31175.0" y="1402.0" curvePoint="false"/>
 <arcpath id="038" x="31175.0" y="1306.0" curvePoint="false"/>
 <arcpath id="039" x="31175.0" y="1252.0" curvePoint="false"/>
 <arcpath id="040" x="31175.0" y="1156.0" curvePoint="false"/>
 <arcpath id="041" x="31175.0" y="1102.0" curvePoint="false"/>
 <arcpath id="042" x="26164.0" y="1006.0" curvePoint="false"/>
 <arcpath id="043" x="26161.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.when.NOT_GKSeeBall to Keeper.GKDefend.when.NOT_GKSeeBall.held" source="Keeper.GKDefend.when.NOT_GKSeeBall" target="Keeper.GKDefend.when.NOT_GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26161.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="26158.0" y="1006.0" curvePoint="false"/>
 <arcpath id="002" x="24795.0" y="1102.0" curvePoint="false"/>
 <arcpath id="003" x="24795.0" y="1156.0" curvePoint="false"/>
 <arcpath id="004" x="25046.0" y="1252.0" curvePoint="false"/>
 <arcpath id="005" x="25046.0" y="1275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.when.NOT_GKSeeBall to NOT_Keeper.GKSeeBall" source="Keeper.GKDefend.when.NOT_GKSeeBall" target="NOT_Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26161.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="26164.0" y="1006.0" curvePoint="false"/>
 <arcpath id="002" x="31175.0" y="1102.0" curvePoint="false"/>
 <arcpath id="003" x="31175.0" y="1156.0" curvePoint="false"/>
 <arcpath id="004" x="31175.0" y="1252.0" curvePoint="false"/>
 <arcpath id="005" x="31175.0" y="1306.0" curvePoint="false"/>
 <arcpath id="006" x="31175.0" y="1402.0" curvePoint="false"/>
 <arcpath id="007" x="31175.0" y="1456.0" curvePoint="false"/>
 <arcpath id="008" x="31175.0" y="1552.0" curvePoint="false"/>
 <arcpath id="009" x="31175.0" y="1606.0" curvePoint="false"/>
 <arcpath id="010" x="31175.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="31175.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="31175.0" y="1852.0" curvePoint="false"/>
 <arcpath id="013" x="31175.0" y="1906.0" curvePoint="false"/>
 <arcpath id="014" x="29895.0" y="2002.0" curvePoint="false"/>
 <arcpath id="015" x="29895.0" y="2056.0" curvePoint="false"/>
 <arcpath id="016" x="29895.0" y="2152.0" curvePoint="false"/>
 <arcpath id="017" x="29895.0" y="2206.0" curvePoint="false"/>
 <arcpath id="018" x="29895.0" y="2302.0" curvePoint="false"/>
 <arcpath id="019" x="29895.0" y="2356.0" curvePoint="false"/>
 <arcpath id="020" x="29895.0" y="2452.0" curvePoint="false"/>
 <arcpath id="021" x="29895.0" y="2506.0" curvePoint="false"/>
 <arcpath id="022" x="28975.0" y="2602.0" curvePoint="false"/>
 <arcpath id="023" x="28975.0" y="2656.0" curvePoint="false"/>
 <arcpath id="024" x="28935.0" y="2752.0" curvePoint="false"/>
 <arcpath id="025" x="28935.0" y="2806.0" curvePoint="false"/>
 <arcpath id="026" x="28935.0" y="2902.0" curvePoint="false"/>
 <arcpath id="027" x="28935.0" y="2956.0" curvePoint="false"/>
 <arcpath id="028" x="28935.0" y="3052.0" curvePoint="false"/>
 <arcpath id="029" x="28935.0" y="3106.0" curvePoint="false"/>
 <arcpath id="030" x="28935.0" y="3202.0" curvePoint="false"/>
 <arcpath id="031" x="28935.0" y="3256.0" curvePoint="false"/>
 <arcpath id="032" x="28935.0" y="3352.0" curvePoint="false"/>
 <arcpath id="033" x="28935.0" y="3406.0" curvePoint="false"/>
 <arcpath id="034" x="28935.0" y="3502.0" curvePoint="false"/>
 <arcpath id="035" x="28935.0" y="3556.0" curvePoint="false"/>
 <arcpath id="036" x="28935.0" y="3652.0" curvePoint="false"/>
 <arcpath id="037" x="28935.0" y="3706.0" curvePoint="false"/>
 <arcpath id="038" x="28935.0" y="3802.0" curvePoint="false"/>
 <arcpath id="039" x="28935.0" y="3856.0" curvePoint="false"/>
 <arcpath id="040" x="28935.0" y="3948.0" curvePoint="false"/>
 <arcpath id="041" x="9266.0" y="3948.0" curvePoint="false"/>
 <arcpath id="042" x="9266.0" y="3952.0" curvePoint="false"/>
 <arcpath id="043" x="9263.0" y="3975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.when.NOT_GKSeeBall.held to Keeper.GKDefend.start.Go2HomePosition" source="Keeper.GKDefend.when.NOT_GKSeeBall.held" target="Keeper.GKDefend.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25046.0" y="1275.0" curvePoint="false"/>
 <arcpath id="001" x="25046.0" y="1306.0" curvePoint="false"/>
 <arcpath id="002" x="25060.0" y="1402.0" curvePoint="false"/>
 <arcpath id="003" x="25060.0" y="1425.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.start.Go2HomePosition to action.Keeper.Go2HomePosition" source="Keeper.GKDefend.start.Go2HomePosition" target="action.Keeper.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25060.0" y="1425.0" curvePoint="false"/>
 <arcpath id="001" x="25063.0" y="1456.0" curvePoint="false"/>
 <arcpath id="002" x="24415.0" y="1552.0" curvePoint="false"/>
 <arcpath id="003" x="24415.0" y="1606.0" curvePoint="false"/>
 <arcpath id="004" x="25000.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="25000.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="25755.0" y="1852.0" curvePoint="false"/>
 <arcpath id="007" x="25755.0" y="1906.0" curvePoint="false"/>
 <arcpath id="008" x="25755.0" y="2002.0" curvePoint="false"/>
 <arcpath id="009" x="25755.0" y="2056.0" curvePoint="false"/>
 <arcpath id="010" x="25635.0" y="2152.0" curvePoint="false"/>
 <arcpath id="011" x="25635.0" y="2206.0" curvePoint="false"/>
 <arcpath id="012" x="25841.0" y="2302.0" curvePoint="false"/>
 <arcpath id="013" x="25841.0" y="2356.0" curvePoint="false"/>
 <arcpath id="014" x="26035.0" y="2452.0" curvePoint="false"/>
 <arcpath id="015" x="26035.0" y="2506.0" curvePoint="false"/>
 <arcpath id="016" x="26459.0" y="2602.0" curvePoint="false"/>
 <arcpath id="017" x="26459.0" y="2656.0" curvePoint="false"/>
 <arcpath id="018" x="26568.0" y="2752.0" curvePoint="false"/>
 <arcpath id="019" x="26568.0" y="2806.0" curvePoint="false"/>
 <arcpath id="020" x="26546.0" y="2902.0" curvePoint="false"/>
 <arcpath id="021" x="26540.0" y="2925.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.start.Go2HomePosition to Keeper.GKDefend.Go2HomePosition.running" source="Keeper.GKDefend.start.Go2HomePosition" target="Keeper.GKDefend.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25060.0" y="1425.0" curvePoint="false"/>
 <arcpath id="001" x="25057.0" y="1456.0" curvePoint="false"/>
 <arcpath id="002" x="22975.0" y="1552.0" curvePoint="false"/>
 <arcpath id="003" x="22975.0" y="1606.0" curvePoint="false"/>
 <arcpath id="004" x="23691.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="23691.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.Go2HomePosition to Keeper.GKDefend.stop.Go2HomePosition" source="action.Keeper.Go2HomePosition" target="Keeper.GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26540.0" y="2925.0" curvePoint="false"/>
 <arcpath id="001" x="26537.0" y="2956.0" curvePoint="false"/>
 <arcpath id="002" x="24836.0" y="3052.0" curvePoint="false"/>
 <arcpath id="003" x="24833.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.Go2HomePosition.running to Keeper.GKDefend.stop.Go2HomePosition" source="Keeper.GKDefend.Go2HomePosition.running" target="Keeper.GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="23691.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="23691.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="23687.0" y="1852.0" curvePoint="false"/>
 <arcpath id="003" x="23687.0" y="1906.0" curvePoint="false"/>
 <arcpath id="004" x="24455.0" y="2002.0" curvePoint="false"/>
 <arcpath id="005" x="24455.0" y="2056.0" curvePoint="false"/>
 <arcpath id="006" x="24715.0" y="2152.0" curvePoint="false"/>
 <arcpath id="007" x="24715.0" y="2206.0" curvePoint="false"/>
 <arcpath id="008" x="25149.0" y="2302.0" curvePoint="false"/>
 <arcpath id="009" x="25149.0" y="2356.0" curvePoint="false"/>
 <arcpath id="010" x="24915.0" y="2452.0" curvePoint="false"/>
 <arcpath id="011" x="24915.0" y="2506.0" curvePoint="false"/>
 <arcpath id="012" x="25191.0" y="2602.0" curvePoint="false"/>
 <arcpath id="013" x="25191.0" y="2656.0" curvePoint="false"/>
 <arcpath id="014" x="25149.0" y="2752.0" curvePoint="false"/>
 <arcpath id="015" x="25149.0" y="2806.0" curvePoint="false"/>
 <arcpath id="016" x="24815.0" y="2902.0" curvePoint="false"/>
 <arcpath id="017" x="24815.0" y="2956.0" curvePoint="false"/>
 <arcpath id="018" x="24830.0" y="3052.0" curvePoint="false"/>
 <arcpath id="019" x="24833.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.GKDefend.stop.Go2HomePosition" source="Keeper.GKInPosition" target="Keeper.GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6723.0" y="3225.0" curvePoint="false"/>
 <arcpath id="001" x="6720.0" y="3202.0" curvePoint="false"/>
 <arcpath id="002" x="24830.0" y="3106.0" curvePoint="false"/>
 <arcpath id="003" x="24833.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.stop.Go2HomePosition to Keeper.GKDefend.end" source="Keeper.GKDefend.stop.Go2HomePosition" target="Keeper.GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24833.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="24836.0" y="3106.0" curvePoint="false"/>
 <arcpath id="002" x="22795.0" y="3202.0" curvePoint="false"/>
 <arcpath id="003" x="22795.0" y="3256.0" curvePoint="false"/>
 <arcpath id="004" x="22795.0" y="3352.0" curvePoint="false"/>
 <arcpath id="005" x="22795.0" y="3406.0" curvePoint="false"/>
 <arcpath id="006" x="22795.0" y="3502.0" curvePoint="false"/>
 <arcpath id="007" x="22795.0" y="3556.0" curvePoint="false"/>
 <arcpath id="008" x="22795.0" y="3652.0" curvePoint="false"/>
 <arcpath id="009" x="22795.0" y="3706.0" curvePoint="false"/>
 <arcpath id="010" x="22795.0" y="3802.0" curvePoint="false"/>
 <arcpath id="011" x="22795.0" y="3856.0" curvePoint="false"/>
 <arcpath id="012" x="22795.0" y="3952.0" curvePoint="false"/>
 <arcpath id="013" x="22795.0" y="4006.0" curvePoint="false"/>
 <arcpath id="014" x="22795.0" y="4102.0" curvePoint="false"/>
 <arcpath id="015" x="22795.0" y="4156.0" curvePoint="false"/>
 <arcpath id="016" x="22795.0" y="4252.0" curvePoint="false"/>
 <arcpath id="017" x="22795.0" y="4306.0" curvePoint="false"/>
 <arcpath id="018" x="22795.0" y="4402.0" curvePoint="false"/>
 <arcpath id="019" x="22795.0" y="4456.0" curvePoint="false"/>
 <arcpath id="020" x="22795.0" y="4552.0" curvePoint="false"/>
 <arcpath id="021" x="22795.0" y="4606.0" curvePoint="false"/>
 <arcpath id="022" x="22795.0" y="4702.0" curvePoint="false"/>
 <arcpath id="023" x="22795.0" y="4756.0" curvePoint="false"/>
 <arcpath id="024" x="22795.0" y="4852.0" curvePoint="false"/>
 <arcpath id="025" x="22795.0" y="4906.0" curvePoint="false"/>
 <arcpath id="026" x="22795.0" y="5002.0" curvePoint="false"/>
 <arcpath id="027" x="22795.0" y="5056.0" curvePoint="false"/>
 <arcpath id="028" x="22795.0" y="5060.0" curvePoint="false"/>
 <arcpath id="029" x="25095.0" y="5060.0" curvePoint="false"/>
 <arcpath id="030" x="25095.0" y="5152.0" curvePoint="false"/>
 <arcpath id="031" x="25095.0" y="5206.0" curvePoint="false"/>
 <arcpath id="032" x="25095.0" y="5302.0" curvePoint="false"/>
 <arcpath id="033" x="25095.0" y="5356.0" curvePoint="false"/>
 <arcpath id="034" x="25095.0" y="5452.0" curvePoint="false"/>
 <arcpath id="035" x="25095.0" y="5506.0" curvePoint="false"/>
 <arcpath id="036" x="24456.0" y="5602.0" curvePoint="false"/>
 <arcpath id="037" x="24453.0" y="5625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.stop.Go2HomePosition to Keeper.GKInPosition" source="Keeper.GKDefend.stop.Go2HomePosition" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24833.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="24830.0" y="3106.0" curvePoint="false"/>
 <arcpath id="002" x="6720.0" y="3202.0" curvePoint="false"/>
 <arcpath id="003" x="6723.0" y="3225.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.end to Keeper.GKDefend.finish" source="Keeper.GKDefend.end" target="Keeper.GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24453.0" y="5625.0" curvePoint="false"/>
 <arcpath id="001" x="24453.0" y="5656.0" curvePoint="false"/>
 <arcpath id="002" x="24450.0" y="5752.0" curvePoint="false"/>
 <arcpath id="003" x="24453.0" y="5775.0" curvePoint="false"/>
</arc>
<arc id="task.Keeper.GKDefend to Keeper.GKDefend.finish" source="task.Keeper.GKDefend" target="Keeper.GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="22360.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="22360.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="22405.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="22405.0" y="1006.0" curvePoint="false"/>
 <arcpath id="004" x="20335.0" y="1102.0" curvePoint="false"/>
 <arcpath id="005" x="20335.0" y="1156.0" curvePoint="false"/>
 <arcpath id="006" x="20439.0" y="1252.0" curvePoint="false"/>
 <arcpath id="007" x="20439.0" y="1306.0" curvePoint="false"/>
 <arcpath id="008" x="20335.0" y="1402.0" curvePoint="false"/>
 <arcpath id="009" x="20335.0" y="1456.0" curvePoint="false"/>
 <arcpath id="010" x="21195.0" y="1552.0" curvePoint="false"/>
 <arcpath id="011" x="21195.0" y="1606.0" curvePoint="false"/>
 <arcpath id="012" x="21399.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="21399.0" y="1756.0" curvePoint="false"/>
 <arcpath id="014" x="21195.0" y="1852.0" curvePoint="false"/>
 <arcpath id="015" x="21195.0" y="1906.0" curvePoint="false"/>
 <arcpath id="016" x="22255.0" y="2002.0" curvePoint="false"/>
 <arcpath id="017" x="22255.0" y="2056.0" curvePoint="false"/>
 <arcpath id="018" x="22255.0" y="2152.0" curvePoint="false"/>
 <arcpath id="019" x="22255.0" y="2206.0" curvePoint="false"/>
 <arcpath id="020" x="22255.0" y="2302.0" curvePoint="false"/>
 <arcpath id="021" x="22255.0" y="2356.0" curvePoint="false"/>
 <arcpath id="022" x="22255.0" y="2452.0" curvePoint="false"/>
 <arcpath id="023" x="22255.0" y="2506.0" curvePoint="false"/>
 <arcpath id="024" x="22255.0" y="2602.0" curvePoint="false"/>
 <arcpath id="025" x="22255.0" y="2656.0" curvePoint="false"/>
 <arcpath id="026" x="22255.0" y="2752.0" curvePoint="false"/>
 <arcpath id="027" x="22255.0" y="2806.0" curvePoint="false"/>
 <arcpath id="028" x="22255.0" y="2902.0" curvePoint="false"/>
 <arcpath id="029" x="22255.0" y="2956.0" curvePoint="false"/>
 <arcpath id="030" x="22035.0" y="3052.0" curvePoint="false"/>
 <arcpath id="031" x="22035.0" y="3106.0" curvePoint="false"/>
 <arcpath id="032" x="22835.0" y="3202.0" curvePoint="false"/>
 <arcpath id="033" x="22835.0" y="3256.0" curvePoint="false"/>
 <arcpath id="034" x="22835.0" y="3352.0" curvePoint="false"/>
 <arcpath id="035" x="22835.0" y="3406.0" curvePoint="false"/>
 <arcpath id="036" x="22835.0" y="3502.0" curvePoint="false"/>
 <arcpath id="037" x="22835.0" y="3556.0" curvePoint="false"/>
 <arcpath id="038" x="22835.0" y="3652.0" curvePoint="false"/>
 <arcpath id="039" x="22835.0" y="3706.0" curvePoint="false"/>
 <arcpath id="040" x="22835.0" y="3802.0" curvePoint="false"/>
 <arcpath id="041" x="22835.0" y="3856.0" curvePoint="false"/>
 <arcpath id="042" x="22835.0" y="3952.0" curvePoint="false"/>
 <arcpath id="043" x="22835.0" y="4006.0" curvePoint="false"/>
 <arcpath id="044" x="22835.0" y="4102.0" curvePoint="false"/>
 <arcpath id="045" x="22835.0" y="4156.0" curvePoint="false"/>
 <arcpath id="046" x="22835.0" y="4252.0" curvePoint="false"/>
 <arcpath id="047" x="22835.0" y="4306.0" curvePoint="false"/>
 <arcpath id="048" x="22835.0" y="4402.0" curvePoint="false"/>
 <arcpath id="049" x="22835.0" y="4456.0" curvePoint="false"/>
 <arcpath id="050" x="22835.0" y="4552.0" curvePoint="false"/>
 <arcpath id="051" x="22835.0" y="4606.0" curvePoint="false"/>
 <arcpath id="052" x="22835.0" y="4702.0" curvePoint="false"/>
 <arcpath id="053" x="22835.0" y="4756.0" curvePoint="false"/>
 <arcpath id="054" x="22835.0" y="4852.0" curvePoint="false"/>
 <arcpath id="055" x="22835.0" y="4906.0" curvePoint="false"/>
 <arcpath id="056" x="22835.0" y="5002.0" curvePoint="false"/>
 <arcpath id="057" x="22835.0" y="5056.0" curvePoint="false"/>
 <arcpath id="058" x="22835.0" y="5064.0" curvePoint="false"/>
 <arcpath id="059" x="25135.0" y="5064.0" curvePoint="false"/>
 <arcpath id="060" x="25135.0" y="5152.0" curvePoint="false"/>
 <arcpath id="061" x="25135.0" y="5206.0" curvePoint="false"/>
 <arcpath id="062" x="25135.0" y="5302.0" curvePoint="false"/>
 <arcpath id="063" x="25135.0" y="5356.0" curvePoint="false"/>
 <arcpath id="064" x="25135.0" y="5452.0" curvePoint="false"/>
 <arcpath id="065" x="25135.0" y="5506.0" curvePoint="false"/>
 <arcpath id="066" x="25135.0" y="5602.0" curvePoint="false"/>
 <arcpath id="067" x="25135.0" y="5656.0" curvePoint="false"/>
 <arcpath id="068" x="24456.0" y="5752.0" curvePoint="false"/>
 <arcpath id="069" x="24453.0" y="5775.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.finish to Keeper.GKTask.loop" source="Keeper.GKDefend.finish" target="Keeper.GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24453.0" y="5775.0" curvePoint="false"/>
 <arcpath id="001" x="24453.0" y="5806.0" curvePoint="false"/>
 <arcpath id="002" x="24056.0" y="5902.0" curvePoint="false"/>
 <arcpath id="003" x="24053.0" y="5925.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.begin to Keeper.GKTask.when.GKHasBall" source="Keeper.GKTask.begin" target="Keeper.GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25913.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="25907.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="24395.0" y="202.0" curvePoint="false"/>
 <arcpath id="003" x="24395.0" y="256.0" curvePoint="false"/>
 <arcpath id="004" x="24612.0" y="352.0" curvePoint="false"/>
 <arcpath id="005" x="24612.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Keeper.GKTask.when.GKHasBall" source="Keeper.GKHasBall" target="Keeper.GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6163.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6172.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="6172.0" y="2376.0" curvePoint="false"/>
 <arcpath id="003" x="25831.0" y="2376.0" curvePoint="false"/>
 <arcpath id="004" x="25831.0" y="2356.0" curvePoint="false"/>
 <arcpath id="005" x="25831.0" y="2302.0" curvePoint="false"/>
 <arcpath id="006" x="25555.0" y="2206.0" curvePoint="false"/>
 <arcpath id="007" x="25555.0" y="2152.0" curvePoint="false"/>
 <arcpath id="008" x="25575.0" y="2056.0" curvePoint="false"/>
 <arcpath id="009" x="25575.0" y="2002.0" curvePoint="false"/>
 <arcpath id="010" x="24915.0" y="1906.0" curvePoint="false"/>
 <arcpath id="011" x="24915.0" y="1852.0" curvePoint="false"/>
 <arcpath id="012" x="24990.0" y="1756.0" curvePoint="false"/>
 <arcpath id="013" x="24990.0" y="1702.0" curvePoint="false"/>
 <arcpath id="014" x="24235.0" y="1606.0" curvePoint="false"/>
 <arcpath id="015" x="24235.0" y="1552.0" curvePoint="false"/>
 <arcpath id="016" x="25369.0" y="1456.0" curvePoint="false"/>
 <arcpath id="017" x="25369.0" y="1402.0" curvePoint="false"/>
 <arcpath id="018" x="25369.0" y="1306.0" curvePoint="false"/>
 <arcpath id="019" x="25369.0" y="1252.0" curvePoint="false"/>
 <arcpath id="020" x="24915.0" y="1156.0" curvePoint="false"/>
 <arcpath id="021" x="24915.0" y="1102.0" curvePoint="false"/>
 <arcpath id="022" x="24754.0" y="1006.0" curvePoint="false"/>
 <arcpath id="023" x="24754.0" y="952.0" curvePoint="false"/>
 <arcpath id="024" x="24375.0" y="856.0" curvePoint="false"/>
 <arcpath id="025" x="24375.0" y="802.0" curvePoint="false"/>
 <arcpath id="026" x="24892.0" y="706.0" curvePoint="false"/>
 <arcpath id="027" x="24892.0" y="652.0" curvePoint="false"/>
 <arcpath id="028" x="25284.0" y="556.0" curvePoint="false"/>
 <arcpath id="029" x="25284.0" y="502.0" curvePoint="false"/>
 <arcpath id="030" x="24615.0" y="406.0" curvePoint="false"/>
 <arcpath id="031" x="24612.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.when.GKHasBall to Keeper.GKTask.when.GKHasBall.held" source="Keeper.GKTask.when.GKHasBall" target="Keeper.GKTask.when.GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24612.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="24609.0" y="406.0" curvePoint="false"/>
 <arcpath id="002" x="19973.0" y="502.0" curvePoint="false"/>
 <arcpath id="003" x="19973.0" y="525.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.when.GKHasBall to Keeper.GKHasBall" source="Keeper.GKTask.when.GKHasBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24612.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="24615.0" y="406.0" curvePoint="false"/>
 <arcpath id="002" x="25284.0" y="502.0" curvePoint="false"/>
 <arcpath id="003" x="25284.0" y="556.0" curvePoint="false"/>
 <arcpath id="004" x="24892.0" y="652.0" curvePoint="false"/>
 <arcpath id="005" x="24892.0" y="706.0" curvePoint="false"/>
 <arcpath id="006" x="24375.0" y="802.0" curvePoint="false"/>
 <arcpath id="007" x="24375.0" y="856.0" curvePoint="false"/>
 <arcpath id="008" x="24754.0" y="952.0" curvePoint="false"/>
 <arcpath id="009" x="24754.0" y="1006.0" curvePoint="false"/>
 <arcpath id="010" x="24915.0" y="1102.0" curvePoint="false"/>
 <arcpath id="011" x="24915.0" y="1156.0" curvePoint="false"/>
 <arcpath id="012" x="25369.0" y="1252.0" curvePoint="false"/>
 <arcpath id="013" x="25369.0" y="1306.0" curvePoint="false"/>
 <arcpath id="014" x="25369.0" y="1402.0" curvePoint="false"/>
 <arcpath id="015" x="25369.0" y="1456.0" curvePoint="false"/>
 <arcpath id="016" x="24235.0" y="1552.0" curvePoint="false"/>
 <arcpath id="017" x="24235.0" y="1606.0" curvePoint="false"/>
 <arcpath id="018" x="24990.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="24990.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="24915.0" y="1852.0" curvePoint="false"/>
 <arcpath id="021" x="24915.0" y="1906.0" curvePoint="false"/>
 <arcpath id="022" x="25575.0" y="2002.0" curvePoint="false"/>
 <arcpath id="023" x="25575.0" y="2056.0" curvePoint="false"/>
 <arcpath id="024" x="25555.0" y="2152.0" curvePoint="false"/>
 <arcpath id="025" x="25555.0" y="2206.0" curvePoint="false"/>
 <arcpath id="026" x="25831.0" y="2302.0" curvePoint="false"/>
 <arcpath id="027" x="25831.0" y="2356.0" curvePoint="false"/>
 <arcpath id="028" x="25831.0" y="2376.0" curvePoint="false"/>
 <arcpath id="029" x="6172.0" y="2376.0" curvePoint="false"/>
 <arcpath id="030" x="6172.0" y="2452.0" curvePoint="false"/>
 <arcpath id="031" x="6163.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.when.GKHasBall.held to Keeper.GKTask.call.DistributeBall2Teammates" source="Keeper.GKTask.when.GKHasBall.held" target="Keeper.GKTask.call.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19973.0" y="525.0" curvePoint="false"/>
 <arcpath id="001" x="19973.0" y="556.0" curvePoint="false"/>
 <arcpath id="002" x="19973.0" y="652.0" curvePoint="false"/>
 <arcpath id="003" x="19973.0" y="675.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.call.DistributeBall2Teammates to task.Keeper.DistributeBall2Teammates" source="Keeper.GKTask.call.DistributeBall2Teammates" target="task.Keeper.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19973.0" y="675.0" curvePoint="false"/>
 <arcpath id="001" x="19970.0" y="706.0" curvePoint="false"/>
 <arcpath id="002" x="19893.0" y="802.0" curvePoint="false"/>
 <arcpath id="003" x="19893.0" y="825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.call.DistributeBall2Teammates to Keeper.DistributeBall2Teammates.begin" source="Keeper.GKTask.call.DistributeBall2Teammates" target="Keeper.DistributeBall2Teammates.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19973.0" y="675.0" curvePoint="false"/>
 <arcpath id="001" x="19976.0" y="706.0" curvePoint="false"/>
 <arcpath id="002" x="22053.0" y="802.0" curvePoint="false"/>
 <arcpath id="003" x="22053.0" y="825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.begin to Keeper.DistributeBall2Teammates.start.KickBall" source="Keeper.DistributeBall2Teammates.begin" target="Keeper.DistributeBall2Teammates.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="22053.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="22053.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="22053.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="22053.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.start.KickBall to action.Keeper.KickBall" source="Keeper.DistributeBall2Teammates.start.KickBall" target="action.Keeper.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="22053.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="22056.0" y="1006.0" curvePoint="false"/>
 <arcpath id="002" x="22255.0" y="1102.0" curvePoint="false"/>
 <arcpath id="003" x="22255.0" y="1156.0" curvePoint="false"/>
 <arcpath id="004" x="22255.0" y="1252.0" curvePoint="false"/>
 <arcpath id="005" x="22255.0" y="1306.0" curvePoint="false"/>
 <arcpath id="006" x="22255.0" y="1402.0" curvePoint="false"/>
 <arcpath id="007" x="22255.0" y="1456.0" curvePoint="false"/>
 <arcpath id="008" x="23075.0" y="1552.0" curvePoint="false"/>
 <arcpath id="009" x="23075.0" y="1606.0" curvePoint="false"/>
 <arcpath id="010" x="23994.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="23994.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="24395.0" y="1852.0" curvePoint="false"/>
 <arcpath id="013" x="24395.0" y="1906.0" curvePoint="false"/>
 <arcpath id="014" x="24535.0" y="2002.0" curvePoint="false"/>
 <arcpath id="015" x="24535.0" y="2056.0" curvePoint="false"/>
 <arcpath id="016" x="25160.0" y="2152.0" curvePoint="false"/>
 <arcpath id="017" x="25160.0" y="2206.0" curvePoint="false"/>
 <arcpath id="018" x="25473.0" y="2302.0" curvePoint="false"/>
 <arcpath id="019" x="25473.0" y="2356.0" curvePoint="false"/>
 <arcpath id="020" x="25135.0" y="2452.0" curvePoint="false"/>
 <arcpath id="021" x="25135.0" y="2506.0" curvePoint="false"/>
 <arcpath id="022" x="25557.0" y="2602.0" curvePoint="false"/>
 <arcpath id="023" x="25557.0" y="2656.0" curvePoint="false"/>
 <arcpath id="024" x="25529.0" y="2752.0" curvePoint="false"/>
 <arcpath id="025" x="25529.0" y="2806.0" curvePoint="false"/>
 <arcpath id="026" x="26125.0" y="2902.0" curvePoint="false"/>
 <arcpath id="027" x="26125.0" y="2956.0" curvePoint="false"/>
 <arcpath id="028" x="26076.0" y="3052.0" curvePoint="false"/>
 <arcpath id="029" x="26076.0" y="3106.0" curvePoint="false"/>
 <arcpath id="030" x="25635.0" y="3202.0" curvePoint="false"/>
 <arcpath id="031" x="25635.0" y="3256.0" curvePoint="false"/>
 <arcpath id="032" x="26250.0" y="3352.0" curvePoint="false"/>
 <arcpath id="033" x="26250.0" y="3406.0" curvePoint="false"/>
 <arcpath id="034" x="26013.0" y="3502.0" curvePoint="false"/>
 <arcpath id="035" x="26013.0" y="3556.0" curvePoint="false"/>
 <arcpath id="036" x="26013.0" y="3564.0" curvePoint="false"/>
 <arcpath id="037" x="25061.0" y="3564.0" curvePoint="false"/>
 <arcpath id="038" x="25061.0" y="3652.0" curvePoint="false"/>
 <arcpath id="039" x="25061.0" y="3706.0" curvePoint="false"/>
 <arcpath id="040" x="25352.0" y="3802.0" curvePoint="false"/>
 <arcpath id="041" x="25352.0" y="3856.0" curvePoint="false"/>
 <arcpath id="042" x="25015.0" y="3952.0" curvePoint="false"/>
 <arcpath id="043" x="25015.0" y="4006.0" curvePoint="false"/>
 <arcpath id="044" x="25596.0" y="4102.0" curvePoint="false"/>
 <arcpath id="045" x="25593.0" y="4125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.start.KickBall to Keeper.DistributeBall2Teammates.KickBall.running" source="Keeper.DistributeBall2Teammates.start.KickBall" target="Keeper.DistributeBall2Teammates.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="22053.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="22050.0" y="1006.0" curvePoint="false"/>
 <arcpath id="002" x="20035.0" y="1102.0" curvePoint="false"/>
 <arcpath id="003" x="20035.0" y="1156.0" curvePoint="false"/>
 <arcpath id="004" x="20053.0" y="1252.0" curvePoint="false"/>
 <arcpath id="005" x="20053.0" y="1275.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.KickBall to Keeper.DistributeBall2Teammates.stop.KickBall" source="action.Keeper.KickBall" target="Keeper.DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25593.0" y="4125.0" curvePoint="false"/>
 <arcpath id="001" x="25593.0" y="4156.0" curvePoint="false"/>
 <arcpath id="002" x="20039.0" y="4252.0" curvePoint="false"/>
 <arcpath id="003" x="20033.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.KickBall.running to Keeper.DistributeBall2Teammates.stop.KickBall" source="Keeper.DistributeBall2Teammates.KickBall.running" target="Keeper.DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="20053.0" y="1275.0" curvePoint="false"/>
 <arcpath id="001" x="20053.0" y="1306.0" curvePoint="false"/>
 <arcpath id="002" x="20035.0" y="1402.0" curvePoint="false"/>
 <arcpath id="003" x="20035.0" y="1456.0" curvePoint="false"/>
 <arcpath id="004" x="20035.0" y="1552.0" curvePoint="false"/>
 <arcpath id="005" x="20035.0" y="1606.0" curvePoint="false"/>
 <arcpath id="006" x="20035.0" y="1702.0" curvePoint="false"/>
 <arcpath id="007" x="20035.0" y="1756.0" curvePoint="false"/>
 <arcpath id="008" x="20035.0" y="1852.0" curvePoint="false"/>
 <arcpath id="009" x="20035.0" y="1906.0" curvePoint="false"/>
 <arcpath id="010" x="20035.0" y="2002.0" curvePoint="false"/>
 <arcpath id="011" x="20035.0" y="2056.0" curvePoint="false"/>
 <arcpath id="012" x="20035.0" y="2152.0" curvePoint="false"/>
 <arcpath id="013" x="20035.0" y="2206.0" curvePoint="false"/>
 <arcpath id="014" x="20035.0" y="2302.0" curvePoint="false"/>
 <arcpath id="015" x="20035.0" y="2356.0" curvePoint="false"/>
 <arcpath id="016" x="20035.0" y="2452.0" curvePoint="false"/>
 <arcpath id="017" x="20035.0" y="2506.0" curvePoint="false"/>
 <arcpath id="018" x="20035.0" y="2602.0" curvePoint="false"/>
 <arcpath id="019" x="20035.0" y="2656.0" curvePoint="false"/>
 <arcpath id="020" x="20035.0" y="2752.0" curvePoint="false"/>
 <arcpath id="021" x="20035.0" y="2806.0" curvePoint="false"/>
 <arcpath id="022" x="20035.0" y="2902.0" curvePoint="false"/>
 <arcpath id="023" x="20035.0" y="2956.0" curvePoint="false"/>
 <arcpath id="024" x="20035.0" y="3052.0" curvePoint="false"/>
 <arcpath id="025" x="20035.0" y="3106.0" curvePoint="false"/>
 <arcpath id="026" x="20035.0" y="3202.0" curvePoint="false"/>
 <arcpath id="027" x="20035.0" y="3256.0" curvePoint="false"/>
 <arcpath id="028" x="20035.0" y="3352.0" curvePoint="false"/>
 <arcpath id="029" x="20035.0" y="3406.0" curvePoint="false"/>
 <arcpath id="030" x="20035.0" y="3502.0" curvePoint="false"/>
 <arcpath id="031" x="20035.0" y="3556.0" curvePoint="false"/>
 <arcpath id="032" x="20035.0" y="3652.0" curvePoint="false"/>
 <arcpath id="033" x="20035.0" y="3706.0" curvePoint="false"/>
 <arcpath id="034" x="20035.0" y="3802.0" curvePoint="false"/>
 <arcpath id="035" x="20035.0" y="3856.0" curvePoint="false"/>
 <arcpath id="036" x="20035.0" y="3952.0" curvePoint="false"/>
 <arcpath id="037" x="20035.0" y="4006.0" curvePoint="false"/>
 <arcpath id="038" x="20035.0" y="4102.0" curvePoint="false"/>
 <arcpath id="039" x="20035.0" y="4156.0" curvePoint="false"/>
 <arcpath id="040" x="20033.0" y="4252.0" curvePoint="false"/>
 <arcpath id="041" x="20033.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.DistributeBall2Teammates.stop.KickBall" source="NOT_Keeper.GKHasBall" target="Keeper.DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6311.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="280.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="280.0" y="2656.0" curvePoint="false"/>
 <arcpath id="004" x="185.0" y="2752.0" curvePoint="false"/>
 <arcpath id="005" x="185.0" y="2806.0" curvePoint="false"/>
 <arcpath id="006" x="185.0" y="2902.0" curvePoint="false"/>
 <arcpath id="007" x="185.0" y="2956.0" curvePoint="false"/>
 <arcpath id="008" x="185.0" y="3052.0" curvePoint="false"/>
 <arcpath id="009" x="185.0" y="3106.0" curvePoint="false"/>
 <arcpath id="010" x="185.0" y="3202.0" curvePoint="false"/>
 <arcpath id="011" x="185.0" y="3256.0" curvePoint="false"/>
 <arcpath id="012" x="185.0" y="3352.0" curvePoint="false"/>
 <arcpath id="013" x="185.0" y="3406.0" curvePoint="false"/>
 <arcpath id="014" x="185.0" y="3502.0" curvePoint="false"/>
 <arcpath id="015" x="185.0" y="3556.0" curvePoint="false"/>
 <arcpath id="016" x="185.0" y="3652.0" curvePoint="false"/>
 <arcpath id="017" x="185.0" y="3706.0" curvePoint="false"/>
 <arcpath id="018" x="185.0" y="3802.0" curvePoint="false"/>
 <arcpath id="019" x="185.0" y="3856.0" curvePoint="false"/>
 <arcpath id="020" x="185.0" y="3952.0" curvePoint="false"/>
 <arcpath id="021" x="185.0" y="4006.0" curvePoint="false"/>
 <arcpath id="022" x="185.0" y="4102.0" curvePoint="false"/>
 <arcpath id="023" x="185.0" y="4156.0" curvePoint="false"/>
 <arcpath id="024" x="20027.0" y="4252.0" curvePoint="false"/>
 <arcpath id="025" x="20033.0" y="4275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.stop.KickBall to Keeper.DistributeBall2Teammates.end" source="Keeper.DistributeBall2Teammates.stop.KickBall" target="Keeper.DistributeBall2Teammates.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="20033.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="20033.0" y="4306.0" curvePoint="false"/>
 <arcpath id="002" x="20033.0" y="4402.0" curvePoint="false"/>
 <arcpath id="003" x="20033.0" y="4425.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.stop.KickBall to NOT_Keeper.GKHasBall" source="Keeper.DistributeBall2Teammates.stop.KickBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="20033.0" y="4275.0" curvePoint="false"/>
 <arcpath id="001" x="20027.0" y="4252.0" curvePoint="false"/>
 <arcpath id="002" x="185.0" y="4156.0" curvePoint="false"/>
 <arcpath id="003" x="185.0" y="4102.0" curvePoint="false"/>
 <arcpath id="004" x="185.0" y="4006.0" curvePoint="false"/>
 <arcpath id="005" x="185.0" y="3952.0" curvePoint="false"/>
 <arcpath id="006" x="185.0" y="3856.0" curvePoint="false"/>
 <arcpath id="007" x="185.0" y="3802.0" curvePoint="false"/>
 <arcpath id="008" x="185.0" y="3706.0" curvePoint="false"/>
 <arcpath id="009" x="185.0" y="3652.0" curvePoint="false"/>
 <arcpath id="010" x="185.0" y="3556.0" curvePoint="false"/>
 <arcpath id="011" x="185.0" y="3502.0" curvePoint="false"/>
 <arcpath id="012" x="185.0" y="3406.0" curvePoint="false"/>
 <arcpath id="013" x="185.0" y="3352.0" curvePoint="false"/>
 <arcpath id="014" x="185.0" y="3256.0" curvePoint="false"/>
 <arcpath id="015" x="185.0" y="3202.0" curvePoint="false"/>
 <arcpath id="016" x="185.0" y="3106.0" curvePoint="false"/>
 <arcpath id="017" x="185.0" y="3052.0" curvePoint="false"/>
 <arcpath id="018" x="185.0" y="2956.0" curvePoint="false"/>
 <arcpath id="019" x="185.0" y="2902.0" curvePoint="false"/>
 <arcpath id="020" x="185.0" y="2806.0" curvePoint="false"/>
 <arcpath id="021" x="185.0" y="2752.0" curvePoint="false"/>
 <arcpath id="022" x="280.0" y="2656.0" curvePoint="false"/>
 <arcpath id="023" x="280.0" y="2602.0" curvePoint="false"/>
 <arcpath id="024" x="6311.0" y="2506.0" curvePoint="false"/>
 <arcpath id="025" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.end to Keeper.DistributeBall2Teammates.finish" source="Keeper.DistributeBall2Teammates.end" target="Keeper.DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="20033.0" y="4425.0" curvePoint="false"/>
 <arcpath id="001" x="20033.0" y="4456.0" curvePoint="false"/>
 <arcpath id="002" x="20050.0" y="4552.0" curvePoint="false"/>
 <arcpath id="003" x="20053.0" y="4575.0" curvePoint="false"/>
</arc>
<arc id="task.Keeper.DistributeBall2Teammates to Keeper.DistributeBall2Teammates.finish" source="task.Keeper.DistributeBall2Teammates" target="Keeper.DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19893.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="19893.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="19875.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="19875.0" y="1006.0" curvePoint="false"/>
 <arcpath id="004" x="20075.0" y="1102.0" curvePoint="false"/>
 <arcpath id="005" x="20075.0" y="1156.0" curvePoint="false"/>
 <arcpath id="006" x="20419.0" y="1252.0" curvePoint="false"/>
 <arcpath id="007" x="20419.0" y="1306.0" curvePoint="false"/>
 <arcpath id="008" x="20075.0" y="1402.0" curvePoint="false"/>
 <arcpath id="009" x="20075.0" y="1456.0" curvePoint="false"/>
 <arcpath id="010" x="20075.0" y="1552.0" curvePoint="false"/>
 <arcpath id="011" x="20075.0" y="1606.0" curvePoint="false"/>
 <arcpath id="012" x="20075.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="20075.0" y="1756.0" curvePoint="false"/>
 <arcpath id="014" x="20075.0" y="1852.0" curvePoint="false"/>
 <arcpath id="015" x="20075.0" y="1906.0" curvePoint="false"/>
 <arcpath id="016" x="20075.0" y="2002.0" curvePoint="false"/>
 <arcpath id="017" x="20075.0" y="2056.0" curvePoint="false"/>
 <arcpath id="018" x="20075.0" y="2152.0" curvePoint="false"/>
 <arcpath id="019" x="20075.0" y="2206.0" curvePoint="false"/>
 <arcpath id="020" x="20075.0" y="2302.0" curvePoint="false"/>
 <arcpath id="021" x="20075.0" y="2356.0" curvePoint="false"/>
 <arcpath id="022" x="20075.0" y="2452.0" curvePoint="false"/>
 <arcpath id="023" x="20075.0" y="2506.0" curvePoint="false"/>
 <arcpath id="024" x="20075.0" y="2602.0" curvePoint="false"/>
 <arcpath id="025" x="20075.0" y="2656.0" curvePoint="false"/>
 <arcpath id="026" x="20075.0" y="2752.0" curvePoint="false"/>
 <arcpath id="027" x="20075.0" y="2806.0" curvePoint="false"/>
 <arcpath id="028" x="20075.0" y="2902.0" curvePoint="false"/>
 <arcpath id="029" x="20075.0" y="2956.0" curvePoint="false"/>
 <arcpath id="030" x="20075.0" y="3052.0" curvePoint="false"/>
 <arcpath id="031" x="20075.0" y="3106.0" curvePoint="false"/>
 <arcpath id="032" x="20075.0" y="3202.0" curvePoint="false"/>
 <arcpath id="033" x="20075.0" y="3256.0" curvePoint="false"/>
 <arcpath id="034" x="20075.0" y="3352.0" curvePoint="false"/>
 <arcpath id="035" x="20075.0" y="3406.0" curvePoint="false"/>
 <arcpath id="036" x="20075.0" y="3502.0" curvePoint="false"/>
 <arcpath id="037" x="20075.0" y="3556.0" curvePoint="false"/>
 <arcpath id="038" x="20075.0" y="3652.0" curvePoint="false"/>
 <arcpath id="039" x="20075.0" y="3706.0" curvePoint="false"/>
 <arcpath id="040" x="20075.0" y="3802.0" curvePoint="false"/>
 <arcpath id="041" x="20075.0" y="3856.0" curvePoint="false"/>
 <arcpath id="042" x="20075.0" y="3952.0" curvePoint="false"/>
 <arcpath id="043" x="20075.0" y="4006.0" curvePoint="false"/>
 <arcpath id="044" x="20075.0" y="4102.0" curvePoint="false"/>
 <arcpath id="045" x="20075.0" y="4156.0" curvePoint="false"/>
 <arcpath id="046" x="20378.0" y="4252.0" curvePoint="false"/>
 <arcpath id="047" x="20378.0" y="4306.0" curvePoint="false"/>
 <arcpath id="048" x="20308.0" y="4402.0" curvePoint="false"/>
 <arcpath id="049" x="20308.0" y="4456.0" curvePoint="false"/>
 <arcpath id="050" x="20056.0" y="4552.0" curvePoint="false"/>
 <arcpath id="051" x="20053.0" y="4575.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.finish to Keeper.GKTask.loop" source="Keeper.DistributeBall2Teammates.finish" target="Keeper.GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="20053.0" y="4575.0" curvePoint="false"/>
 <arcpath id="001" x="20053.0" y="4606.0" curvePoint="false"/>
 <arcpath id="002" x="20035.0" y="4702.0" curvePoint="false"/>
 <arcpath id="003" x="20035.0" y="4756.0" curvePoint="false"/>
 <arcpath id="004" x="20035.0" y="4852.0" curvePoint="false"/>
 <arcpath id="005" x="20035.0" y="4906.0" curvePoint="false"/>
 <arcpath id="006" x="20035.0" y="5002.0" curvePoint="false"/>
 <arcpath id="007" x="20035.0" y="5056.0" curvePoint="false"/>
 <arcpath id="008" x="20035.0" y="5152.0" curvePoint="false"/>
 <arcpath id="009" x="20035.0" y="5206.0" curvePoint="false"/>
 <arcpath id="010" x="20035.0" y="5302.0" curvePoint="false"/>
 <arcpath id="011" x="20035.0" y="5356.0" curvePoint="false"/>
 <arcpath id="012" x="20035.0" y="5452.0" curvePoint="false"/>
 <arcpath id="013" x="20035.0" y="5506.0" curvePoint="false"/>
 <arcpath id="014" x="20035.0" y="5602.0" curvePoint="false"/>
 <arcpath id="015" x="20035.0" y="5656.0" curvePoint="false"/>
 <arcpath id="016" x="20035.0" y="5752.0" curvePoint="false"/>
 <arcpath id="017" x="20035.0" y="5806.0" curvePoint="false"/>
 <arcpath id="018" x="24050.0" y="5902.0" curvePoint="false"/>
 <arcpath id="019" x="24053.0" y="5925.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.loop to Keeper.GKTask.loop.exit" source="Keeper.GKTask.loop" target="Keeper.GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24053.0" y="5925.0" curvePoint="false"/>
 <arcpath id="001" x="24050.0" y="5956.0" curvePoint="false"/>
 <arcpath id="002" x="24053.0" y="6052.0" curvePoint="false"/>
 <arcpath id="003" x="24053.0" y="6075.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GameOver to Keeper.GKTask.loop.exit" source="Keeper.GameOver" target="Keeper.GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5323.0" y="6225.0" curvePoint="false"/>
 <arcpath id="001" x="5326.0" y="6202.0" curvePoint="false"/>
 <arcpath id="002" x="24050.0" y="6106.0" curvePoint="false"/>
 <arcpath id="003" x="24053.0" y="6075.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.loop.exit to Keeper.GKTask.after.loop" source="Keeper.GKTask.loop.exit" target="Keeper.GKTask.after.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24053.0" y="6075.0" curvePoint="false"/>
 <arcpath id="001" x="24056.0" y="6106.0" curvePoint="false"/>
 <arcpath id="002" x="23975.0" y="6202.0" curvePoint="false"/>
 <arcpath id="003" x="23975.0" y="6256.0" curvePoint="false"/>
 <arcpath id="004" x="23993.0" y="6352.0" curvePoint="false"/>
 <arcpath id="005" x="23993.0" y="6375.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.loop.exit to Keeper.GameOver" source="Keeper.GKTask.loop.exit" target="Keeper.GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24053.0" y="6075.0" curvePoint="false"/>
 <arcpath id="001" x="24050.0" y="6106.0" curvePoint="false"/>
 <arcpath id="002" x="5326.0" y="6202.0" curvePoint="false"/>
 <arcpath id="003" x="5323.0" y="6225.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.loop to Keeper.GKTask.loop.again" source="Keeper.GKTask.loop" target="Keeper.GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24053.0" y="5925.0" curvePoint="false"/>
 <arcpath id="001" x="24056.0" y="5956.0" curvePoint="false"/>
 <arcpath id="002" x="25270.0" y="6052.0" curvePoint="false"/>
 <arcpath id="003" x="25273.0" y="6075.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GameOver to Keeper.GKTask.loop.again" source="NOT_Keeper.GameOver" target="Keeper.GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5476.0" y="6225.0" curvePoint="false"/>
 <arcpath id="001" x="5479.0" y="6202.0" curvePoint="false"/>
 <arcpath id="002" x="25273.0" y="6106.0" curvePoint="false"/>
 <arcpath id="003" x="25273.0" y="6075.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.loop.again to Keeper.GKTask.begin" source="Keeper.GKTask.loop.again" target="Keeper.GKTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25273.0" y="6075.0" curvePoint="false"/>
 <arcpath id="001" x="25276.0" y="6052.0" curvePoint="false"/>
 <arcpath id="002" x="31215.0" y="5956.0" curvePoint="false"/>
 <arcpath id="003" x="31215.0" y="5902.0" curvePoint="false"/>
 <arcpath id="004" x="31215.0" y="5806.0" curvePoint="false"/>
 <arcpath id="005" x="31215.0" y="5752.0" curvePoint="false"/>
 <arcpath id="006" x="31215.0" y="5656.0" curvePoint="false"/>
 <arcpath id="007" x="31215.0" y="5602.0" curvePoint="false"/>
 <arcpath id="008" x="31215.0" y="5506.0" curvePoint="false"/>
 <arcpath id="009" x="31215.0" y="5452.0" curvePoint="false"/>
 <arcpath id="010" x="31215.0" y="5356.0" curvePoint="false"/>
 <arcpath id="011" x="31215.0" y="5302.0" curvePoint="false"/>
 <arcpath id="012" x="31215.0" y="5206.0" curvePoint="false"/>
 <arcpath id="013" x="31215.0" y="5152.0" curvePoint="false"/>
 <arcpath id="014" x="31215.0" y="5056.0" curvePoint="false"/>
 <arcpath id="015" x="31215.0" y="5002.0" curvePoint="false"/>
 <arcpath id="016" x="31215.0" y="4906.0" curvePoint="false"/>
 <arcpath id="017" x="31215.0" y="4852.0" curvePoint="false"/>
 <arcpath id="018" x="31215.0" y="4756.0" curvePoint="false"/>
 <arcpath id="019" x="31215.0" y="4702.0" curvePoint="false"/>
 <arcpath id="020" x="31215.0" y="4606.0" curvePoint="false"/>
 <arcpath id="021" x="31215.0" y="4552.0" curvePoint="false"/>
 <arcpath id="022" x="31215.0" y="4456.0" curvePoint="false"/>
 <arcpath id="023" x="31215.0" y="4402.0" curvePoint="false"/>
 <arcpath id="024" x="31215.0" y="4306.0" curvePoint="false"/>
 <arcpath id="025" x="31215.0" y="4252.0" curvePoint="false"/>
 <arcpath id="026" x="31215.0" y="4156.0" curvePoint="false"/>
 <arcpath id="027" x="31215.0" y="4102.0" curvePoint="false"/>
 <arcpath id="028" x="31215.0" y="4006.0" curvePoint="false"/>
 <arcpath id="029" x="31215.0" y="3952.0" curvePoint="false"/>
 <arcpath id="030" x="31215.0" y="3856.0" curvePoint="false"/>
 <arcpath id="031" x="31215.0" y="3802.0" curvePoint="false"/>
 <arcpath id="032" x="31215.0" y="3706.0" curvePoint="false"/>
 <arcpath id="033" x="31215.0" y="3652.0" curvePoint="false"/>
 <arcpath id="034" x="31215.0" y="3556.0" curvePoint="false"/>
 <arcpath id="035" x="31215.0" y="3502.0" curvePoint="false"/>
 <arcpath id="036" x="31215.0" y="3406.0" curvePoint="false"/>
 <arcpath id="037" x="31215.0" y="3352.0" curvePoint="false"/>
 <arcpath id="038" x="31215.0" y="3256.0" curvePoint="false"/>
 <arcpath id="039" x="31215.0" y="3202.0" curvePoint="false"/>
 <arcpath id="040" x="31215.0" y="3106.0" curvePoint="false"/>
 <arcpath id="041" x="31215.0" y="3052.0" curvePoint="false"/>
 <arcpath id="042" x="31215.0" y="2956.0" curvePoint="false"/>
 <arcpath id="043" x="31215.0" y="2902.0" curvePoint="false"/>
 <arcpath id="044" x="31215.0" y="2806.0" curvePoint="false"/>
 <arcpath id="045" x="31215.0" y="2752.0" curvePoint="false"/>
 <arcpath id="046" x="31215.0" y="2656.0" curvePoint="false"/>
 <arcpath id="047" x="31215.0" y="2602.0" curvePoint="false"/>
 <arcpath id="048" x="31215.0" y="2506.0" curvePoint="false"/>
 <arcpath id="049" x="31215.0" y="2452.0" curvePoint="false"/>
 <arcpath id="050" x="31215.0" y="2356.0" curvePoint="false"/>
 <arcpath id="051" x="31215.0" y="2302.0" curvePoint="false"/>
 <arcpath id="052" x="31215.0" y="2206.0" curvePoint="false"/>
 <arcpath id="053" x="31215.0" y="2152.0" curvePoint="false"/>
 <arcpath id="054" x="31215.0" y="2056.0" curvePoint="false"/>
 <arcpath id="055" x="31215.0" y="2002.0" curvePoint="false"/>
 <arcpath id="056" x="31215.0" y="1906.0" curvePoint="false"/>
 <arcpath id="057" x="31215.0" y="1852.0" curvePoint="false"/>
 <arcpath id="058" x="31215.0" y="1756.0" curvePoint="false"/>
 <arcpath id="059" x="31215.0" y="1702.0" curvePoint="false"/>
 <arcpath id="060" x="31215.0" y="1606.0" curvePoint="false"/>
 <arcpath id="061" x="31215.0" y="1552.0" curvePoint="false"/>
 <arcpath id="062" x="31215.0" y="1456.0" curvePoint="false"/>
 <arcpath id="063" x="31215.0" y="1402.0" curvePoint="false"/>
 <arcpath id="064" x="31215.0" y="1306.0" curvePoint="false"/>
 <arcpath id="065" x="31215.0" y="1252.0" curvePoint="false"/>
 <arcpath id="066" x="31215.0" y="1156.0" curvePoint="false"/>
 <arcpath id="067" x="31215.0" y="1102.0" curvePoint="false"/>
 <arcpath id="068" x="31215.0" y="1006.0" curvePoint="false"/>
 <arcpath id="069" x="31215.0" y="952.0" curvePoint="false"/>
 <arcpath id="070" x="31215.0" y="856.0" curvePoint="false"/>
 <arcpath id="071" x="31215.0" y="802.0" curvePoint="false"/>
 <arcpath id="072" x="31215.0" y="706.0" curvePoint="false"/>
 <arcpath id="073" x="31215.0" y="652.0" curvePoint="false"/>
 <arcpath id="074" x="31215.0" y="556.0" curvePoint="false"/>
 <arcpath id="075" x="31215.0" y="502.0" curvePoint="false"/>
 <arcpath id="076" x="31215.0" y="406.0" curvePoint="false"/>
 <arcpath id="077" x="31215.0" y="352.0" curvePoint="false"/>
 <arcpath id="078" x="31215.0" y="256.0" curvePoint="false"/>
 <arcpath id="079" x="31215.0" y="202.0" curvePoint="false"/>
 <arcpath id="080" x="25919.0" y="106.0" curvePoint="false"/>
 <arcpath id="081" x="25913.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.loop.again to NOT_Keeper.GameOver" source="Keeper.GKTask.loop.again" target="NOT_Keeper.GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25273.0" y="6075.0" curvePoint="false"/>
 <arcpath id="001" x="25273.0" y="6106.0" curvePoint="false"/>
 <arcpath id="002" x="5479.0" y="6202.0" curvePoint="false"/>
 <arcpath id="003" x="5476.0" y="6225.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.after.loop to Keeper.GKTask.call.GKStop" source="Keeper.GKTask.after.loop" target="Keeper.GKTask.call.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="23993.0" y="6375.0" curvePoint="false"/>
 <arcpath id="001" x="23993.0" y="6406.0" curvePoint="false"/>
 <arcpath id="002" x="23993.0" y="6502.0" curvePoint="false"/>
 <arcpath id="003" x="23993.0" y="6525.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.call.GKStop to task.Keeper.GKStop" source="Keeper.GKTask.call.GKStop" target="task.Keeper.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="23993.0" y="6525.0" curvePoint="false"/>
 <arcpath id="001" x="23990.0" y="6556.0" curvePoint="false"/>
 <arcpath id="002" x="19733.0" y="6652.0" curvePoint="false"/>
 <arcpath id="003" x="19733.0" y="6675.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.call.GKStop to Keeper.GKStop.begin" source="Keeper.GKTask.call.GKStop" target="Keeper.GKStop.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="23993.0" y="6525.0" curvePoint="false"/>
 <arcpath id="001" x="23996.0" y="6556.0" curvePoint="false"/>
 <arcpath id="002" x="24033.0" y="6652.0" curvePoint="false"/>
 <arcpath id="003" x="24033.0" y="6675.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.begin to Keeper.GKStop.start.StopGK" source="Keeper.GKStop.begin" target="Keeper.GKStop.start.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24033.0" y="6675.0" curvePoint="false"/>
 <arcpath id="001" x="24033.0" y="6706.0" curvePoint="false"/>
 <arcpath id="002" x="24033.0" y="6802.0" curvePoint="false"/>
 <arcpath id="003" x="24033.0" y="6825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.start.StopGK to action.Keeper.StopGK" source="Keeper.GKStop.start.StopGK" target="action.Keeper.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24033.0" y="6825.0" curvePoint="false"/>
 <arcpath id="001" x="24036.0" y="6856.0" curvePoint="false"/>
 <arcpath id="002" x="24073.0" y="6952.0" curvePoint="false"/>
 <arcpath id="003" x="24073.0" y="6975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.start.StopGK to Keeper.GKStop.StopGK.running" source="Keeper.GKStop.start.StopGK" target="Keeper.GKStop.StopGK.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24033.0" y="6825.0" curvePoint="false"/>
 <arcpath id="001" x="24030.0" y="6856.0" curvePoint="false"/>
 <arcpath id="002" x="19773.0" y="6952.0" curvePoint="false"/>
 <arcpath id="003" x="19773.0" y="6975.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.StopGK to Keeper.GKStop.stop.StopGK" source="action.Keeper.StopGK" target="Keeper.GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24073.0" y="6975.0" curvePoint="false"/>
 <arcpath id="001" x="24076.0" y="7006.0" curvePoint="false"/>
 <arcpath id="002" x="19776.0" y="7102.0" curvePoint="false"/>
 <arcpath id="003" x="19773.0" y="7125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.StopGK.running to Keeper.GKStop.stop.StopGK" source="Keeper.GKStop.StopGK.running" target="Keeper.GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19773.0" y="6975.0" curvePoint="false"/>
 <arcpath id="001" x="19773.0" y="7006.0" curvePoint="false"/>
 <arcpath id="002" x="19770.0" y="7102.0" curvePoint="false"/>
 <arcpath id="003" x="19773.0" y="7125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStopped to Keeper.GKStop.stop.StopGK" source="Keeper.GKStopped" target="Keeper.GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4303.0" y="7275.0" curvePoint="false"/>
 <arcpath id="001" x="4309.0" y="7252.0" curvePoint="false"/>
 <arcpath id="002" x="19770.0" y="7156.0" curvePoint="false"/>
 <arcpath id="003" x="19773.0" y="7125.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.stop.StopGK to Keeper.GKStop.end" source="Keeper.GKStop.stop.StopGK" target="Keeper.GKStop.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19773.0" y="7125.0" curvePoint="false"/>
 <arcpath id="001" x="19776.0" y="7156.0" curvePoint="false"/>
 <arcpath id="002" x="19755.0" y="7252.0" curvePoint="false"/>
 <arcpath id="003" x="19755.0" y="7306.0" curvePoint="false"/>
 <arcpath id="004" x="19773.0" y="7402.0" curvePoint="false"/>
 <arcpath id="005" x="19773.0" y="7425.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.stop.StopGK to Keeper.GKStopped" source="Keeper.GKStop.stop.StopGK" target="Keeper.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19773.0" y="7125.0" curvePoint="false"/>
 <arcpath id="001" x="19770.0" y="7156.0" curvePoint="false"/>
 <arcpath id="002" x="4309.0" y="7252.0" curvePoint="false"/>
 <arcpath id="003" x="4303.0" y="7275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.end to Keeper.GKStop.finish" source="Keeper.GKStop.end" target="Keeper.GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19773.0" y="7425.0" curvePoint="false"/>
 <arcpath id="001" x="19773.0" y="7456.0" curvePoint="false"/>
 <arcpath id="002" x="19756.0" y="7552.0" curvePoint="false"/>
 <arcpath id="003" x="19753.0" y="7575.0" curvePoint="false"/>
</arc>
<arc id="task.Keeper.GKStop to Keeper.GKStop.finish" source="task.Keeper.GKStop" target="Keeper.GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19733.0" y="6675.0" curvePoint="false"/>
 <arcpath id="001" x="19733.0" y="6706.0" curvePoint="false"/>
 <arcpath id="002" x="19715.0" y="6802.0" curvePoint="false"/>
 <arcpath id="003" x="19715.0" y="6856.0" curvePoint="false"/>
 <arcpath id="004" x="19715.0" y="6952.0" curvePoint="false"/>
 <arcpath id="005" x="19715.0" y="7006.0" curvePoint="false"/>
 <arcpath id="006" x="19715.0" y="7102.0" curvePoint="false"/>
 <arcpath id="007" x="19715.0" y="7156.0" curvePoint="false"/>
 <arcpath id="008" x="19715.0" y="7252.0" curvePoint="false"/>
 <arcpath id="009" x="19715.0" y="7306.0" curvePoint="false"/>
 <arcpath id="010" x="19715.0" y="7402.0" curvePoint="false"/>
 <arcpath id="011" x="19715.0" y="7456.0" curvePoint="false"/>
 <arcpath id="012" x="19750.0" y="7552.0" curvePoint="false"/>
 <arcpath id="013" x="19753.0" y="7575.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.finish to Keeper.GKTask.end" source="Keeper.GKStop.finish" target="Keeper.GKTask.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19753.0" y="7575.0" curvePoint="false"/>
 <arcpath id="001" x="19753.0" y="7606.0" curvePoint="false"/>
 <arcpath id="002" x="19753.0" y="7702.0" curvePoint="false"/>
 <arcpath id="003" x="19753.0" y="7725.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.end to Keeper.GKTask.finish" source="Keeper.GKTask.end" target="Keeper.GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19753.0" y="7725.0" curvePoint="false"/>
 <arcpath id="001" x="19753.0" y="7756.0" curvePoint="false"/>
 <arcpath id="002" x="19696.0" y="7852.0" curvePoint="false"/>
 <arcpath id="003" x="19693.0" y="7875.0" curvePoint="false"/>
</arc>
<arc id="task.Keeper.GKTask to Keeper.GKTask.finish" source="task.Keeper.GKTask" target="Keeper.GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19693.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="19693.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="19675.0" y="202.0" curvePoint="false"/>
 <arcpath id="003" x="19675.0" y="256.0" curvePoint="false"/>
 <arcpath id="004" x="19675.0" y="352.0" curvePoint="false"/>
 <arcpath id="005" x="19675.0" y="406.0" curvePoint="false"/>
 <arcpath id="006" x="19675.0" y="502.0" curvePoint="false"/>
 <arcpath id="007" x="19675.0" y="556.0" curvePoint="false"/>
 <arcpath id="008" x="19675.0" y="652.0" curvePoint="false"/>
 <arcpath id="009" x="19675.0" y="706.0" curvePoint="false"/>
 <arcpath id="010" x="19675.0" y="802.0" curvePoint="false"/>
 <arcpath id="011" x="19675.0" y="856.0" curvePoint="false"/>
 <arcpath id="012" x="19675.0" y="952.0" curvePoint="false"/>
 <arcpath id="013" x="19675.0" y="1006.0" curvePoint="false"/>
 <arcpath id="014" x="19675.0" y="1102.0" curvePoint="false"/>
 <arcpath id="015" x="19675.0" y="1156.0" curvePoint="false"/>
 <arcpath id="016" x="19675.0" y="1252.0" curvePoint="false"/>
 <arcpath id="017" x="19675.0" y="1306.0" curvePoint="false"/>
 <arcpath id="018" x="19675.0" y="1402.0" curvePoint="false"/>
 <arcpath id="019" x="19675.0" y="1456.0" curvePoint="false"/>
 <arcpath id="020" x="19675.0" y="1552.0" curvePoint="false"/>
 <arcpath id="021" x="19675.0" y="1606.0" curvePoint="false"/>
 <arcpath id="022" x="19675.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="19675.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="19675.0" y="1852.0" curvePoint="false"/>
 <arcpath id="025" x="19675.0" y="1906.0" curvePoint="false"/>
 <arcpath id="026" x="19675.0" y="2002.0" curvePoint="false"/>
 <arcpath id="027" x="19675.0" y="2056.0" curvePoint="false"/>
 <arcpath id="028" x="19675.0" y="2152.0" curvePoint="false"/>
 <arcpath id="029" x="19675.0" y="2206.0" curvePoint="false"/>
 <arcpath id="030" x="19675.0" y="2302.0" curvePoint="false"/>
 <arcpath id="031" x="19675.0" y="2356.0" curvePoint="false"/>
 <arcpath id="032" x="19675.0" y="2452.0" curvePoint="false"/>
 <arcpath id="033" x="19675.0" y="2506.0" curvePoint="false"/>
 <arcpath id="034" x="19675.0" y="2602.0" curvePoint="false"/>
 <arcpath id="035" x="19675.0" y="2656.0" curvePoint="false"/>
 <arcpath id="036" x="19675.0" y="2752.0" curvePoint="false"/>
 <arcpath id="037" x="19675.0" y="2806.0" curvePoint="false"/>
 <arcpath id="038" x="19675.0" y="2902.0" curvePoint="false"/>
 <arcpath id="039" x="19675.0" y="2956.0" curvePoint="false"/>
 <arcpath id="040" x="19675.0" y="3052.0" curvePoint="false"/>
 <arcpath id="041" x="19675.0" y="3106.0" curvePoint="false"/>
 <arcpath id="042" x="19675.0" y="3202.0" curvePoint="false"/>
 <arcpath id="043" x="19675.0" y="3256.0" curvePoint="false"/>
 <arcpath id="044" x="19675.0" y="3352.0" curvePoint="false"/>
 <arcpath id="045" x="19675.0" y="3406.0" curvePoint="false"/>
 <arcpath id="046" x="19675.0" y="3502.0" curvePoint="false"/>
 <arcpath id="047" x="19675.0" y="3556.0" curvePoint="false"/>
 <arcpath id="048" x="19675.0" y="3652.0" curvePoint="false"/>
 <arcpath id="049" x="19675.0" y="3706.0" curvePoint="false"/>
 <arcpath id="050" x="19675.0" y="3802.0" curvePoint="false"/>
 <arcpath id="051" x="19675.0" y="3856.0" curvePoint="false"/>
 <arcpath id="052" x="19675.0" y="3952.0" curvePoint="false"/>
 <arcpath id="053" x="19675.0" y="4006.0" curvePoint="false"/>
 <arcpath id="054" x="19675.0" y="4102.0" curvePoint="false"/>
 <arcpath id="055" x="19675.0" y="4156.0" curvePoint="false"/>
 <arcpath id="056" x="19675.0" y="4252.0" curvePoint="false"/>
 <arcpath id="057" x="19675.0" y="4306.0" curvePoint="false"/>
 <arcpath id="058" x="19675.0" y="4402.0" curvePoint="false"/>
 <arcpath id="059" x="19675.0" y="4456.0" curvePoint="false"/>
 <arcpath id="060" x="19675.0" y="4552.0" curvePoint="false"/>
 <arcpath id="061" x="19675.0" y="4606.0" curvePoint="false"/>
 <arcpath id="062" x="19675.0" y="4702.0" curvePoint="false"/>
 <arcpath id="063" x="19675.0" y="4756.0" curvePoint="false"/>
 <arcpath id="064" x="19675.0" y="4852.0" curvePoint="false"/>
 <arcpath id="065" x="19675.0" y="4906.0" curvePoint="false"/>
 <arcpath id="066" x="19675.0" y="5002.0" curvePoint="false"/>
 <arcpath id="067" x="19675.0" y="5056.0" curvePoint="false"/>
 <arcpath id="068" x="19675.0" y="5152.0" curvePoint="false"/>
 <arcpath id="069" x="19675.0" y="5206.0" curvePoint="false"/>
 <arcpath id="070" x="19675.0" y="5302.0" curvePoint="false"/>
 <arcpath id="071" x="19675.0" y="5356.0" curvePoint="false"/>
 <arcpath id="072" x="19675.0" y="5452.0" curvePoint="false"/>
 <arcpath id="073" x="19675.0" y="5506.0" curvePoint="false"/>
 <arcpath id="074" x="19675.0" y="5602.0" curvePoint="false"/>
 <arcpath id="075" x="19675.0" y="5656.0" curvePoint="false"/>
 <arcpath id="076" x="19675.0" y="5752.0" curvePoint="false"/>
 <arcpath id="077" x="19675.0" y="5806.0" curvePoint="false"/>
 <arcpath id="078" x="19675.0" y="5902.0" curvePoint="false"/>
 <arcpath id="079" x="19675.0" y="5956.0" curvePoint="false"/>
 <arcpath id="080" x="19675.0" y="6052.0" curvePoint="false"/>
 <arcpath id="081" x="19675.0" y="6106.0" curvePoint="false"/>
 <arcpath id="082" x="19675.0" y="6202.0" curvePoint="false"/>
 <arcpath id="083" x="19675.0" y="6256.0" curvePoint="false"/>
 <arcpath id="084" x="19675.0" y="6352.0" curvePoint="false"/>
 <arcpath id="085" x="19675.0" y="6406.0" curvePoint="false"/>
 <arcpath id="086" x="19675.0" y="6502.0" curvePoint="false"/>
 <arcpath id="087" x="19675.0" y="6556.0" curvePoint="false"/>
 <arcpath id="088" x="19675.0" y="6652.0" curvePoint="false"/>
 <arcpath id="089" x="19675.0" y="6706.0" curvePoint="false"/>
 <arcpath id="090" x="19675.0" y="6802.0" curvePoint="false"/>
 <arcpath id="091" x="19675.0" y="6856.0" curvePoint="false"/>
 <arcpath id="092" x="19675.0" y="6952.0" curvePoint="false"/>
 <arcpath id="093" x="19675.0" y="7006.0" curvePoint="false"/>
 <arcpath id="094" x="19675.0" y="7102.0" curvePoint="false"/>
 <arcpath id="095" x="19675.0" y="7156.0" curvePoint="false"/>
 <arcpath id="096" x="19675.0" y="7252.0" curvePoint="false"/>
 <arcpath id="097" x="19675.0" y="7306.0" curvePoint="false"/>
 <arcpath id="098" x="19675.0" y="7402.0" curvePoint="false"/>
 <arcpath id="099" x="19675.0" y="7456.0" curvePoint="false"/>
 <arcpath id="100" x="19675.0" y="7552.0" curvePoint="false"/>
 <arcpath id="101" x="19675.0" y="7606.0" curvePoint="false"/>
 <arcpath id="102" x="19675.0" y="7702.0" curvePoint="false"/>
 <arcpath id="103" x="19675.0" y="7756.0" curvePoint="false"/>
 <arcpath id="104" x="19690.0" y="7852.0" curvePoint="false"/>
 <arcpath id="105" x="19693.0" y="7875.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.finish to Keeper.plan.done" source="Keeper.GKTask.finish" target="Keeper.plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="19693.0" y="7875.0" curvePoint="false"/>
 <arcpath id="001" x="19693.0" y="7906.0" curvePoint="false"/>
 <arcpath id="002" x="19693.0" y="8002.0" curvePoint="false"/>
 <arcpath id="003" x="19693.0" y="8025.0" curvePoint="false"/>
</arc>
<arc id="action.Back.PassBackToKeeper to Back.PassBackToKeeper.DefPassing" source="action.Back.PassBackToKeeper" target="Back.PassBackToKeeper.DefPassing"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26084.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="26081.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="17880.0" y="1852.0" curvePoint="false"/>
 <arcpath id="003" x="17880.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefPassing to Back.PassBackToKeeper.DefPassing" source="NOT_Back.DefPassing" target="Back.PassBackToKeeper.DefPassing"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10816.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="10816.0" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="17889.0" y="1906.0" curvePoint="false"/>
 <arcpath id="003" x="17880.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.PassBackToKeeper.DefPassing" source="Back.DefHasBall" target="Back.PassBackToKeeper.DefPassing"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5823.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5820.6" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="5820.6" y="1926.0" curvePoint="false"/>
 <arcpath id="003" x="17871.0" y="1926.0" curvePoint="false"/>
 <arcpath id="004" x="17871.0" y="1906.0" curvePoint="false"/>
 <arcpath id="005" x="17880.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="Back.PassBackToKeeper.DefPassing to action.Back.PassBackToKeeper" source="Back.PassBackToKeeper.DefPassing" target="action.Back.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17880.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="17880.0" y="1852.0" curvePoint="false"/>
 <arcpath id="002" x="26081.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="26084.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Back.PassBackToKeeper.DefPassing to Back.DefPassing" source="Back.PassBackToKeeper.DefPassing" target="Back.DefPassing"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17880.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="17883.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="10663.0" y="2002.0" curvePoint="false"/>
 <arcpath id="003" x="10663.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Back.PassBackToKeeper.DefPassing to NOT_Back.DefHasBall" source="Back.PassBackToKeeper.DefPassing" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17880.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="17877.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="17877.0" y="1930.0" curvePoint="false"/>
 <arcpath id="003" x="5964.0" y="1930.0" curvePoint="false"/>
 <arcpath id="004" x="5964.0" y="2002.0" curvePoint="false"/>
 <arcpath id="005" x="5976.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="action.Back.ClearBallUpfield to Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" source="action.Back.ClearBallUpfield" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="27033.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="27033.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="18152.0" y="1852.0" curvePoint="false"/>
 <arcpath id="003" x="18152.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" source="Back.DefHasBall" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5823.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5825.4" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="18140.0" y="1906.0" curvePoint="false"/>
 <arcpath id="003" x="18152.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" source="NOT_BallInOffGoal" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8262.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="8268.0" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="8268.0" y="1938.0" curvePoint="false"/>
 <arcpath id="003" x="18152.0" y="1938.0" curvePoint="false"/>
 <arcpath id="004" x="18152.0" y="1906.0" curvePoint="false"/>
 <arcpath id="005" x="18152.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="BallInGoal to Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" source="BallInGoal" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="11883.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="11883.0" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="18158.0" y="1906.0" curvePoint="false"/>
 <arcpath id="003" x="18152.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal to action.Back.ClearBallUpfield" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" target="action.Back.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="18152.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="18152.0" y="1852.0" curvePoint="false"/>
 <arcpath id="002" x="27033.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="27033.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal to Back.DefHasBall" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="18152.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="18140.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="5825.4" y="2002.0" curvePoint="false"/>
 <arcpath id="003" x="5823.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal to BallInOffGoal" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="18152.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="18146.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="18146.0" y="1934.0" curvePoint="false"/>
 <arcpath id="003" x="8123.0" y="1934.0" curvePoint="false"/>
 <arcpath id="004" x="8123.0" y="2002.0" curvePoint="false"/>
 <arcpath id="005" x="8123.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal to NOT_BallInGoal" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" target="NOT_BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="18152.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="18164.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="12001.0" y="2002.0" curvePoint="false"/>
 <arcpath id="003" x="12001.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="action.Back.ClearBallUpfield to Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" source="action.Back.ClearBallUpfield" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="27033.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="27027.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="17080.0" y="1852.0" curvePoint="false"/>
 <arcpath id="003" x="17080.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" source="Back.DefHasBall" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5823.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5815.8" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="17068.0" y="1906.0" curvePoint="false"/>
 <arcpath id="003" x="17080.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" source="NOT_BallInOffGoal" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8262.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="8262.0" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="8262.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="17092.0" y="1922.0" curvePoint="false"/>
 <arcpath id="004" x="17092.0" y="1906.0" curvePoint="false"/>
 <arcpath id="005" x="17080.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" source="BallInCloseGoal" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6783.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="6780.0" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="6780.0" y="1910.0" curvePoint="false"/>
 <arcpath id="003" x="17074.0" y="1910.0" curvePoint="false"/>
 <arcpath id="004" x="17074.0" y="1906.0" curvePoint="false"/>
 <arcpath id="005" x="17080.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal to action.Back.ClearBallUpfield" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" target="action.Back.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17080.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="17080.0" y="1852.0" curvePoint="false"/>
 <arcpath id="002" x="27027.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="27033.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal to Back.DefHasBall" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17080.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="17068.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="5815.8" y="2002.0" curvePoint="false"/>
 <arcpath id="003" x="5823.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal to BallInOffGoal" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17080.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="17086.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="17086.0" y="1918.0" curvePoint="false"/>
 <arcpath id="003" x="8117.0" y="1918.0" curvePoint="false"/>
 <arcpath id="004" x="8117.0" y="2002.0" curvePoint="false"/>
 <arcpath id="005" x="8123.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal to NOT_BallInCloseGoal" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17080.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="17080.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="17080.0" y="1914.0" curvePoint="false"/>
 <arcpath id="003" x="6936.0" y="1914.0" curvePoint="false"/>
 <arcpath id="004" x="6936.0" y="2002.0" curvePoint="false"/>
 <arcpath id="005" x="6936.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="action.Back.ClearBallUpfield to Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" source="action.Back.ClearBallUpfield" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="27033.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="27021.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="16026.0" y="1852.0" curvePoint="false"/>
 <arcpath id="003" x="16020.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" source="Back.DefHasBall" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5823.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5811.0" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="16014.0" y="1906.0" curvePoint="false"/>
 <arcpath id="003" x="16020.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" source="NOT_BallInOffGoal" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8262.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="8256.0" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="16026.0" y="1906.0" curvePoint="false"/>
 <arcpath id="003" x="16020.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" source="BallInPenaltyArea" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8023.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8018.2" y="1606.0" curvePoint="false"/>
 <arcpath id="002" x="6265.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="6265.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="6265.0" y="1760.0" curvePoint="false"/>
 <arcpath id="005" x="16014.0" y="1760.0" curvePoint="false"/>
 <arcpath id="006" x="16014.0" y="1852.0" curvePoint="false"/>
 <arcpath id="007" x="16020.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea to action.Back.ClearBallUpfield" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" target="action.Back.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16020.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="16026.0" y="1852.0" curvePoint="false"/>
 <arcpath id="002" x="27021.0" y="1756.0" curvePoint="false"/>
 <arcpath id="003" x="27033.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea to Back.DefHasBall" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16020.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="16014.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="5811.0" y="2002.0" curvePoint="false"/>
 <arcpath id="003" x="5823.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea to BallInOffGoal" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16020.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="16020.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="8111.0" y="2002.0" curvePoint="false"/>
 <arcpath id="003" x="8123.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea to NOT_BallInPenaltyArea" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16020.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="16020.0" y="1852.0" curvePoint="false"/>
 <arcpath id="002" x="16020.0" y="1764.0" curvePoint="false"/>
 <arcpath id="003" x="6305.0" y="1764.0" curvePoint="false"/>
 <arcpath id="004" x="6305.0" y="1756.0" curvePoint="false"/>
 <arcpath id="005" x="6305.0" y="1702.0" curvePoint="false"/>
 <arcpath id="006" x="8184.857142857143" y="1606.0" curvePoint="false"/>
 <arcpath id="007" x="8190.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="action.Back.LetBallGo to Back.LetBallGo.DefNoBall" source="action.Back.LetBallGo" target="Back.LetBallGo.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="22013.0" y="2925.0" curvePoint="false"/>
 <arcpath id="001" x="22010.0" y="2956.0" curvePoint="false"/>
 <arcpath id="002" x="12652.0" y="3052.0" curvePoint="false"/>
 <arcpath id="003" x="12640.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefNoBall to Back.LetBallGo.DefNoBall" source="NOT_Back.DefNoBall" target="Back.LetBallGo.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6909.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6903.0" y="2506.0" curvePoint="false"/>
 <arcpath id="002" x="2665.0" y="2602.0" curvePoint="false"/>
 <arcpath id="003" x="2665.0" y="2656.0" curvePoint="false"/>
 <arcpath id="004" x="2665.0" y="2752.0" curvePoint="false"/>
 <arcpath id="005" x="2665.0" y="2806.0" curvePoint="false"/>
 <arcpath id="006" x="3165.0" y="2902.0" curvePoint="false"/>
 <arcpath id="007" x="3165.0" y="2956.0" curvePoint="false"/>
 <arcpath id="008" x="3165.0" y="2968.0" curvePoint="false"/>
 <arcpath id="009" x="12640.0" y="2968.0" curvePoint="false"/>
 <arcpath id="010" x="12640.0" y="3052.0" curvePoint="false"/>
 <arcpath id="011" x="12640.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.LetBallGo.DefNoBall" source="Back.DefHasBall" target="Back.LetBallGo.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5823.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5811.0" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="2585.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="2585.0" y="2206.0" curvePoint="false"/>
 <arcpath id="004" x="2585.0" y="2302.0" curvePoint="false"/>
 <arcpath id="005" x="2585.0" y="2356.0" curvePoint="false"/>
 <arcpath id="006" x="2585.0" y="2452.0" curvePoint="false"/>
 <arcpath id="007" x="2585.0" y="2506.0" curvePoint="false"/>
 <arcpath id="008" x="2585.0" y="2602.0" curvePoint="false"/>
 <arcpath id="009" x="2585.0" y="2656.0" curvePoint="false"/>
 <arcpath id="010" x="2585.0" y="2752.0" curvePoint="false"/>
 <arcpath id="011" x="2585.0" y="2806.0" curvePoint="false"/>
 <arcpath id="012" x="3085.0" y="2902.0" curvePoint="false"/>
 <arcpath id="013" x="3085.0" y="2956.0" curvePoint="false"/>
 <arcpath id="014" x="3085.0" y="2960.0" curvePoint="false"/>
 <arcpath id="015" x="12628.0" y="2960.0" curvePoint="false"/>
 <arcpath id="016" x="12628.0" y="3052.0" curvePoint="false"/>
 <arcpath id="017" x="12640.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="Back.LetBallGo.DefNoBall to action.Back.LetBallGo" source="Back.LetBallGo.DefNoBall" target="action.Back.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12640.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="12652.0" y="3052.0" curvePoint="false"/>
 <arcpath id="002" x="22010.0" y="2956.0" curvePoint="false"/>
 <arcpath id="003" x="22013.0" y="2925.0" curvePoint="false"/>
</arc>
<arc id="Back.LetBallGo.DefNoBall to Back.DefNoBall" source="Back.LetBallGo.DefNoBall" target="Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12640.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="12646.0" y="3052.0" curvePoint="false"/>
 <arcpath id="002" x="12646.0" y="2972.0" curvePoint="false"/>
 <arcpath id="003" x="3205.0" y="2972.0" curvePoint="false"/>
 <arcpath id="004" x="3205.0" y="2956.0" curvePoint="false"/>
 <arcpath id="005" x="3205.0" y="2902.0" curvePoint="false"/>
 <arcpath id="006" x="2705.0" y="2806.0" curvePoint="false"/>
 <arcpath id="007" x="2705.0" y="2752.0" curvePoint="false"/>
 <arcpath id="008" x="2705.0" y="2656.0" curvePoint="false"/>
 <arcpath id="009" x="2705.0" y="2602.0" curvePoint="false"/>
 <arcpath id="010" x="6757.0" y="2506.0" curvePoint="false"/>
 <arcpath id="011" x="6763.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Back.LetBallGo.DefNoBall to NOT_Back.DefHasBall" source="Back.LetBallGo.DefNoBall" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="12640.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="12634.0" y="3052.0" curvePoint="false"/>
 <arcpath id="002" x="12634.0" y="2964.0" curvePoint="false"/>
 <arcpath id="003" x="3125.0" y="2964.0" curvePoint="false"/>
 <arcpath id="004" x="3125.0" y="2956.0" curvePoint="false"/>
 <arcpath id="005" x="3125.0" y="2902.0" curvePoint="false"/>
 <arcpath id="006" x="2625.0" y="2806.0" curvePoint="false"/>
 <arcpath id="007" x="2625.0" y="2752.0" curvePoint="false"/>
 <arcpath id="008" x="2625.0" y="2656.0" curvePoint="false"/>
 <arcpath id="009" x="2625.0" y="2602.0" curvePoint="false"/>
 <arcpath id="010" x="2625.0" y="2506.0" curvePoint="false"/>
 <arcpath id="011" x="2625.0" y="2452.0" curvePoint="false"/>
 <arcpath id="012" x="2625.0" y="2356.0" curvePoint="false"/>
 <arcpath id="013" x="2625.0" y="2302.0" curvePoint="false"/>
 <arcpath id="014" x="2625.0" y="2206.0" curvePoint="false"/>
 <arcpath id="015" x="2625.0" y="2152.0" curvePoint="false"/>
 <arcpath id="016" x="5967.0" y="2056.0" curvePoint="false"/>
 <arcpath id="017" x="5976.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="action.Back.GetOpen to Back.GetOpen.DefOpen" source="action.Back.GetOpen" target="Back.GetOpen.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26173.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="26170.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="15600.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="15600.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Back.GetOpen.DefOpen" source="Keeper.GKHasBall" target="Back.GetOpen.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6163.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6154.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="15502.0" y="2356.0" curvePoint="false"/>
 <arcpath id="003" x="15502.0" y="2302.0" curvePoint="false"/>
 <arcpath id="004" x="15502.0" y="2206.0" curvePoint="false"/>
 <arcpath id="005" x="15502.0" y="2152.0" curvePoint="false"/>
 <arcpath id="006" x="15522.0" y="2056.0" curvePoint="false"/>
 <arcpath id="007" x="15522.0" y="2002.0" curvePoint="false"/>
 <arcpath id="008" x="14862.0" y="1906.0" curvePoint="false"/>
 <arcpath id="009" x="14862.0" y="1852.0" curvePoint="false"/>
 <arcpath id="010" x="14702.0" y="1756.0" curvePoint="false"/>
 <arcpath id="011" x="14702.0" y="1702.0" curvePoint="false"/>
 <arcpath id="012" x="14182.0" y="1606.0" curvePoint="false"/>
 <arcpath id="013" x="14182.0" y="1552.0" curvePoint="false"/>
 <arcpath id="014" x="14962.0" y="1456.0" curvePoint="false"/>
 <arcpath id="015" x="14962.0" y="1402.0" curvePoint="false"/>
 <arcpath id="016" x="15002.0" y="1306.0" curvePoint="false"/>
 <arcpath id="017" x="15002.0" y="1252.0" curvePoint="false"/>
 <arcpath id="018" x="15002.0" y="1156.0" curvePoint="false"/>
 <arcpath id="019" x="15002.0" y="1102.0" curvePoint="false"/>
 <arcpath id="020" x="15606.0" y="1006.0" curvePoint="false"/>
 <arcpath id="021" x="15600.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefOpen to Back.GetOpen.DefOpen" source="NOT_Back.DefOpen" target="Back.GetOpen.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6695.0" y="1125.0" curvePoint="false"/>
 <arcpath id="001" x="6692.0" y="1102.0" curvePoint="false"/>
 <arcpath id="002" x="6692.0" y="1014.0" curvePoint="false"/>
 <arcpath id="003" x="15600.0" y="1014.0" curvePoint="false"/>
 <arcpath id="004" x="15600.0" y="1006.0" curvePoint="false"/>
 <arcpath id="005" x="15600.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Back.GetOpen.DefOpen to action.Back.GetOpen" source="Back.GetOpen.DefOpen" target="action.Back.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15600.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="15600.0" y="952.0" curvePoint="false"/>
 <arcpath id="002" x="26170.0" y="856.0" curvePoint="false"/>
 <arcpath id="003" x="26173.0" y="825.0" curvePoint="false"/>
</arc>
<arc id="Back.GetOpen.DefOpen to Keeper.GKHasBall" source="Back.GetOpen.DefOpen" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15600.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="15606.0" y="1006.0" curvePoint="false"/>
 <arcpath id="002" x="15002.0" y="1102.0" curvePoint="false"/>
 <arcpath id="003" x="15002.0" y="1156.0" curvePoint="false"/>
 <arcpath id="004" x="15002.0" y="1252.0" curvePoint="false"/>
 <arcpath id="005" x="15002.0" y="1306.0" curvePoint="false"/>
 <arcpath id="006" x="14962.0" y="1402.0" curvePoint="false"/>
 <arcpath id="007" x="14962.0" y="1456.0" curvePoint="false"/>
 <arcpath id="008" x="14182.0" y="1552.0" curvePoint="false"/>
 <arcpath id="009" x="14182.0" y="1606.0" curvePoint="false"/>
 <arcpath id="010" x="14702.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="14702.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="14862.0" y="1852.0" curvePoint="false"/>
 <arcpath id="013" x="14862.0" y="1906.0" curvePoint="false"/>
 <arcpath id="014" x="15522.0" y="2002.0" curvePoint="false"/>
 <arcpath id="015" x="15522.0" y="2056.0" curvePoint="false"/>
 <arcpath id="016" x="15502.0" y="2152.0" curvePoint="false"/>
 <arcpath id="017" x="15502.0" y="2206.0" curvePoint="false"/>
 <arcpath id="018" x="15502.0" y="2302.0" curvePoint="false"/>
 <arcpath id="019" x="15502.0" y="2356.0" curvePoint="false"/>
 <arcpath id="020" x="6154.0" y="2452.0" curvePoint="false"/>
 <arcpath id="021" x="6163.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Back.GetOpen.DefOpen to Back.DefOpen" source="Back.GetOpen.DefOpen" target="Back.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15600.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="15594.0" y="1006.0" curvePoint="false"/>
 <arcpath id="002" x="15594.0" y="1010.0" curvePoint="false"/>
 <arcpath id="003" x="6560.0" y="1010.0" curvePoint="false"/>
 <arcpath id="004" x="6560.0" y="1102.0" curvePoint="false"/>
 <arcpath id="005" x="6563.0" y="1125.0" curvePoint="false"/>
</arc>
<arc id="action.Back.MarkAttacker to Back.MarkAttacker.DefMarking" source="action.Back.MarkAttacker" target="Back.MarkAttacker.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26018.0" y="1275.0" curvePoint="false"/>
 <arcpath id="001" x="26012.0" y="1306.0" curvePoint="false"/>
 <arcpath id="002" x="15640.0" y="1402.0" curvePoint="false"/>
 <arcpath id="003" x="15640.0" y="1425.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Back.MarkAttacker.DefMarking" source="BallInPenaltyArea" target="Back.MarkAttacker.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8023.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8017.0" y="1552.0" curvePoint="false"/>
 <arcpath id="002" x="15646.0" y="1456.0" curvePoint="false"/>
 <arcpath id="003" x="15640.0" y="1425.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefMarking to Back.MarkAttacker.DefMarking" source="NOT_Back.DefMarking" target="Back.MarkAttacker.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7616.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="7616.0" y="1552.0" curvePoint="false"/>
 <arcpath id="002" x="15640.0" y="1456.0" curvePoint="false"/>
 <arcpath id="003" x="15640.0" y="1425.0" curvePoint="false"/>
</arc>
<arc id="Back.MarkAttacker.DefMarking to action.Back.MarkAttacker" source="Back.MarkAttacker.DefMarking" target="action.Back.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15640.0" y="1425.0" curvePoint="false"/>
 <arcpath id="001" x="15640.0" y="1402.0" curvePoint="false"/>
 <arcpath id="002" x="26012.0" y="1306.0" curvePoint="false"/>
 <arcpath id="003" x="26018.0" y="1275.0" curvePoint="false"/>
</arc>
<arc id="Back.MarkAttacker.DefMarking to BallInPenaltyArea" source="Back.MarkAttacker.DefMarking" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15640.0" y="1425.0" curvePoint="false"/>
 <arcpath id="001" x="15646.0" y="1456.0" curvePoint="false"/>
 <arcpath id="002" x="8017.0" y="1552.0" curvePoint="false"/>
 <arcpath id="003" x="8023.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="Back.MarkAttacker.DefMarking to Back.DefMarking" source="Back.MarkAttacker.DefMarking" target="Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="15640.0" y="1425.0" curvePoint="false"/>
 <arcpath id="001" x="15634.0" y="1456.0" curvePoint="false"/>
 <arcpath id="002" x="7460.0" y="1552.0" curvePoint="false"/>
 <arcpath id="003" x="7463.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="action.Back.TackleAttacker to Back.TackleAttacker.DefHasBall" source="action.Back.TackleAttacker" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25188.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="25182.0" y="2206.0" curvePoint="false"/>
 <arcpath id="002" x="17112.0" y="2302.0" curvePoint="false"/>
 <arcpath id="003" x="17100.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="Back.DefMarking to Back.TackleAttacker.DefHasBall" source="Back.DefMarking" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7463.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="7463.0" y="1606.0" curvePoint="false"/>
 <arcpath id="002" x="7525.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="7525.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="6685.0" y="1852.0" curvePoint="false"/>
 <arcpath id="005" x="6685.0" y="1906.0" curvePoint="false"/>
 <arcpath id="006" x="7425.0" y="2002.0" curvePoint="false"/>
 <arcpath id="007" x="7425.0" y="2056.0" curvePoint="false"/>
 <arcpath id="008" x="7405.0" y="2152.0" curvePoint="false"/>
 <arcpath id="009" x="7405.0" y="2206.0" curvePoint="false"/>
 <arcpath id="010" x="7405.0" y="2222.0" curvePoint="false"/>
 <arcpath id="011" x="17094.0" y="2222.0" curvePoint="false"/>
 <arcpath id="012" x="17094.0" y="2302.0" curvePoint="false"/>
 <arcpath id="013" x="17100.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Back.TackleAttacker.DefHasBall" source="BallInPenaltyArea" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8023.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8020.6" y="1606.0" curvePoint="false"/>
 <arcpath id="002" x="7485.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="7485.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="6645.0" y="1852.0" curvePoint="false"/>
 <arcpath id="005" x="6645.0" y="1906.0" curvePoint="false"/>
 <arcpath id="006" x="7385.0" y="2002.0" curvePoint="false"/>
 <arcpath id="007" x="7385.0" y="2056.0" curvePoint="false"/>
 <arcpath id="008" x="7365.0" y="2152.0" curvePoint="false"/>
 <arcpath id="009" x="7365.0" y="2206.0" curvePoint="false"/>
 <arcpath id="010" x="7365.0" y="2218.0" curvePoint="false"/>
 <arcpath id="011" x="17088.0" y="2218.0" curvePoint="false"/>
 <arcpath id="012" x="17088.0" y="2302.0" curvePoint="false"/>
 <arcpath id="013" x="17100.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to Back.TackleAttacker.DefHasBall" source="NOT_BallMoving2Goal" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7896.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="7902.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="17109.0" y="2356.0" curvePoint="false"/>
 <arcpath id="003" x="17100.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Back.TackleAttacker.DefHasBall" source="NOT_Keeper.GKHasBall" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6323.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="17091.0" y="2356.0" curvePoint="false"/>
 <arcpath id="003" x="17100.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Back.TackleAttacker.DefHasBall" source="NOT_Back.DefHasBall" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5976.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5976.0" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="7445.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="7445.0" y="2206.0" curvePoint="false"/>
 <arcpath id="004" x="7445.0" y="2226.0" curvePoint="false"/>
 <arcpath id="005" x="17100.0" y="2226.0" curvePoint="false"/>
 <arcpath id="006" x="17100.0" y="2302.0" curvePoint="false"/>
 <arcpath id="007" x="17100.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="Back.DefNoBall to Back.TackleAttacker.DefHasBall" source="Back.DefNoBall" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6763.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6769.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="6769.0" y="2360.0" curvePoint="false"/>
 <arcpath id="003" x="17097.0" y="2360.0" curvePoint="false"/>
 <arcpath id="004" x="17097.0" y="2356.0" curvePoint="false"/>
 <arcpath id="005" x="17100.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="Back.TackleAttacker.DefHasBall to action.Back.TackleAttacker" source="Back.TackleAttacker.DefHasBall" target="action.Back.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17100.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="17112.0" y="2302.0" curvePoint="false"/>
 <arcpath id="002" x="25182.0" y="2206.0" curvePoint="false"/>
 <arcpath id="003" x="25188.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="Back.TackleAttacker.DefHasBall to Back.DefMarking" source="Back.TackleAttacker.DefHasBall" target="Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17100.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="17094.0" y="2302.0" curvePoint="false"/>
 <arcpath id="002" x="17094.0" y="2222.0" curvePoint="false"/>
 <arcpath id="003" x="7405.0" y="2222.0" curvePoint="false"/>
 <arcpath id="004" x="7405.0" y="2206.0" curvePoint="false"/>
 <arcpath id="005" x="7405.0" y="2152.0" curvePoint="false"/>
 <arcpath id="006" x="7425.0" y="2056.0" curvePoint="false"/>
 <arcpath id="007" x="7425.0" y="2002.0" curvePoint="false"/>
 <arcpath id="008" x="6685.0" y="1906.0" curvePoint="false"/>
 <arcpath id="009" x="6685.0" y="1852.0" curvePoint="false"/>
 <arcpath id="010" x="7525.0" y="1756.0" curvePoint="false"/>
 <arcpath id="011" x="7525.0" y="1702.0" curvePoint="false"/>
 <arcpath id="012" x="7463.0" y="1606.0" curvePoint="false"/>
 <arcpath id="013" x="7463.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="Back.TackleAttacker.DefHasBall to BallInPenaltyArea" source="Back.TackleAttacker.DefHasBall" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17100.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="17088.0" y="2302.0" curvePoint="false"/>
 <arcpath id="002" x="17088.0" y="2218.0" curvePoint="false"/>
 <arcpath id="003" x="7365.0" y="2218.0" curvePoint="false"/>
 <arcpath id="004" x="7365.0" y="2206.0" curvePoint="false"/>
 <arcpath id="005" x="7365.0" y="2152.0" curvePoint="false"/>
 <arcpath id="006" x="7385.0" y="2056.0" curvePoint="false"/>
 <arcpath id="007" x="7385.0" y="2002.0" curvePoint="false"/>
 <arcpath id="008" x="6645.0" y="1906.0" curvePoint="false"/>
 <arcpath id="009" x="6645.0" y="1852.0" curvePoint="false"/>
 <arcpath id="010" x="7485.0" y="1756.0" curvePoint="false"/>
 <arcpath id="011" x="7485.0" y="1702.0" curvePoint="false"/>
 <arcpath id="012" x="8020.6" y="1606.0" curvePoint="false"/>
 <arcpath id="013" x="8023.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="Back.TackleAttacker.DefHasBall to NOT_BallMoving2Goal" source="Back.TackleAttacker.DefHasBall" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17100.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="17109.0" y="2356.0" curvePoint="false"/>
 <arcpath id="002" x="7902.0" y="2452.0" curvePoint="false"/>
 <arcpath id="003" x="7896.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Back.TackleAttacker.DefHasBall to NOT_Keeper.GKHasBall" source="Back.TackleAttacker.DefHasBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17100.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="17091.0" y="2356.0" curvePoint="false"/>
 <arcpath id="002" x="6323.0" y="2452.0" curvePoint="false"/>
 <arcpath id="003" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Back.TackleAttacker.DefHasBall to Back.DefHasBall" source="Back.TackleAttacker.DefHasBall" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17100.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="17106.0" y="2302.0" curvePoint="false"/>
 <arcpath id="002" x="17106.0" y="2230.0" curvePoint="false"/>
 <arcpath id="003" x="7485.0" y="2230.0" curvePoint="false"/>
 <arcpath id="004" x="7485.0" y="2206.0" curvePoint="false"/>
 <arcpath id="005" x="7485.0" y="2152.0" curvePoint="false"/>
 <arcpath id="006" x="5835.0" y="2056.0" curvePoint="false"/>
 <arcpath id="007" x="5823.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Back.TackleAttacker.DefHasBall to NOT_Back.DefNoBall" source="Back.TackleAttacker.DefHasBall" target="NOT_Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="17100.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="17103.0" y="2356.0" curvePoint="false"/>
 <arcpath id="002" x="17103.0" y="2364.0" curvePoint="false"/>
 <arcpath id="003" x="6912.0" y="2364.0" curvePoint="false"/>
 <arcpath id="004" x="6912.0" y="2452.0" curvePoint="false"/>
 <arcpath id="005" x="6909.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="action.Back.HoldZone to Back.HoldZone.DefOpen" source="action.Back.HoldZone" target="Back.HoldZone.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25733.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="25724.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="16460.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="16460.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefOpen to Back.HoldZone.DefOpen" source="NOT_Back.DefOpen" target="Back.HoldZone.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6695.0" y="1125.0" curvePoint="false"/>
 <arcpath id="001" x="6698.0" y="1102.0" curvePoint="false"/>
 <arcpath id="002" x="6698.0" y="1022.0" curvePoint="false"/>
 <arcpath id="003" x="16463.0" y="1022.0" curvePoint="false"/>
 <arcpath id="004" x="16463.0" y="1006.0" curvePoint="false"/>
 <arcpath id="005" x="16460.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Back.HoldZone.DefOpen to action.Back.HoldZone" source="Back.HoldZone.DefOpen" target="action.Back.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16460.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="16460.0" y="952.0" curvePoint="false"/>
 <arcpath id="002" x="25724.0" y="856.0" curvePoint="false"/>
 <arcpath id="003" x="25733.0" y="825.0" curvePoint="false"/>
</arc>
<arc id="Back.HoldZone.DefOpen to Back.DefOpen" source="Back.HoldZone.DefOpen" target="Back.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="16460.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="16457.0" y="1006.0" curvePoint="false"/>
 <arcpath id="002" x="16457.0" y="1018.0" curvePoint="false"/>
 <arcpath id="003" x="6566.0" y="1018.0" curvePoint="false"/>
 <arcpath id="004" x="6566.0" y="1102.0" curvePoint="false"/>
 <arcpath id="005" x="6563.0" y="1125.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.begin to Back.DefenderTask.when.DefHasBall" source="Back.DefenderTask.begin" target="Back.DefenderTask.when.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25333.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="25321.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="24315.0" y="202.0" curvePoint="false"/>
 <arcpath id="003" x="24315.0" y="256.0" curvePoint="false"/>
 <arcpath id="004" x="24333.0" y="352.0" curvePoint="false"/>
 <arcpath id="005" x="24333.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.DefenderTask.when.DefHasBall" source="Back.DefHasBall" target="Back.DefenderTask.when.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5823.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5830.2" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="5830.2" y="1946.0" curvePoint="false"/>
 <arcpath id="003" x="24739.0" y="1946.0" curvePoint="false"/>
 <arcpath id="004" x="24739.0" y="1906.0" curvePoint="false"/>
 <arcpath id="005" x="24739.0" y="1852.0" curvePoint="false"/>
 <arcpath id="006" x="24970.0" y="1756.0" curvePoint="false"/>
 <arcpath id="007" x="24970.0" y="1702.0" curvePoint="false"/>
 <arcpath id="008" x="24155.0" y="1606.0" curvePoint="false"/>
 <arcpath id="009" x="24155.0" y="1552.0" curvePoint="false"/>
 <arcpath id="010" x="25349.0" y="1456.0" curvePoint="false"/>
 <arcpath id="011" x="25349.0" y="1402.0" curvePoint="false"/>
 <arcpath id="012" x="25349.0" y="1306.0" curvePoint="false"/>
 <arcpath id="013" x="25349.0" y="1252.0" curvePoint="false"/>
 <arcpath id="014" x="24835.0" y="1156.0" curvePoint="false"/>
 <arcpath id="015" x="24835.0" y="1102.0" curvePoint="false"/>
 <arcpath id="016" x="24355.0" y="1006.0" curvePoint="false"/>
 <arcpath id="017" x="24355.0" y="952.0" curvePoint="false"/>
 <arcpath id="018" x="24295.0" y="856.0" curvePoint="false"/>
 <arcpath id="019" x="24295.0" y="802.0" curvePoint="false"/>
 <arcpath id="020" x="24631.0" y="706.0" curvePoint="false"/>
 <arcpath id="021" x="24631.0" y="652.0" curvePoint="false"/>
 <arcpath id="022" x="24659.0" y="556.0" curvePoint="false"/>
 <arcpath id="023" x="24659.0" y="502.0" curvePoint="false"/>
 <arcpath id="024" x="24336.0" y="406.0" curvePoint="false"/>
 <arcpath id="025" x="24333.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.DefHasBall to Back.DefenderTask.when.DefHasBall.held" source="Back.DefenderTask.when.DefHasBall" target="Back.DefenderTask.when.DefHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24333.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="24330.0" y="406.0" curvePoint="false"/>
 <arcpath id="002" x="24353.0" y="502.0" curvePoint="false"/>
 <arcpath id="003" x="24353.0" y="525.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.DefHasBall to Back.DefHasBall" source="Back.DefenderTask.when.DefHasBall" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24333.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="24336.0" y="406.0" curvePoint="false"/>
 <arcpath id="002" x="24659.0" y="502.0" curvePoint="false"/>
 <arcpath id="003" x="24659.0" y="556.0" curvePoint="false"/>
 <arcpath id="004" x="24631.0" y="652.0" curvePoint="false"/>
 <arcpath id="005" x="24631.0" y="706.0" curvePoint="false"/>
 <arcpath id="006" x="24295.0" y="802.0" curvePoint="false"/>
 <arcpath id="007" x="24295.0" y="856.0" curvePoint="false"/>
 <arcpath id="008" x="24355.0" y="952.0" curvePoint="false"/>
 <arcpath id="009" x="24355.0" y="1006.0" curvePoint="false"/>
 <arcpath id="010" x="24835.0" y="1102.0" curvePoint="false"/>
 <arcpath id="011" x="24835.0" y="1156.0" curvePoint="false"/>
 <arcpath id="012" x="25349.0" y="1252.0" curvePoint="false"/>
 <arcpath id="013" x="25349.0" y="1306.0" curvePoint="false"/>
 <arcpath id="014" x="25349.0" y="1402.0" curvePoint="false"/>
 <arcpath id="015" x="25349.0" y="1456.0" curvePoint="false"/>
 <arcpath id="016" x="24155.0" y="1552.0" curvePoint="false"/>
 <arcpath id="017" x="24155.0" y="1606.0" curvePoint="false"/>
 <arcpath id="018" x="24970.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="24970.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="24739.0" y="1852.0" curvePoint="false"/>
 <arcpath id="021" x="24739.0" y="1906.0" curvePoint="false"/>
 <arcpath id="022" x="24739.0" y="1946.0" curvePoint="false"/>
 <arcpath id="023" x="5830.2" y="1946.0" curvePoint="false"/>
 <arcpath id="024" x="5830.2" y="2002.0" curvePoint="false"/>
 <arcpath id="025" x="5823.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.DefHasBall.held to Back.DefenderTask.call.PlayTheBall" source="Back.DefenderTask.when.DefHasBall.held" target="Back.DefenderTask.call.PlayTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24353.0" y="525.0" curvePoint="false"/>
 <arcpath id="001" x="24353.0" y="556.0" curvePoint="false"/>
 <arcpath id="002" x="24353.0" y="652.0" curvePoint="false"/>
 <arcpath id="003" x="24353.0" y="675.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.call.PlayTheBall to task.Back.PlayTheBall" source="Back.DefenderTask.call.PlayTheBall" target="task.Back.PlayTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24353.0" y="675.0" curvePoint="false"/>
 <arcpath id="001" x="24350.0" y="706.0" curvePoint="false"/>
 <arcpath id="002" x="20193.0" y="802.0" curvePoint="false"/>
 <arcpath id="003" x="20193.0" y="825.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.call.PlayTheBall to Back.PlayTheBall.begin" source="Back.DefenderTask.call.PlayTheBall" target="Back.PlayTheBall.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24353.0" y="675.0" curvePoint="false"/>
 <arcpath id="001" x="24356.0" y="706.0" curvePoint="false"/>
 <arcpath id="002" x="24733.0" y="802.0" curvePoint="false"/>
 <arcpath id="003" x="24733.0" y="825.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.begin to Back.PlayTheBall.PassOrClear.PassBack" source="Back.PlayTheBall.begin" target="Back.PlayTheBall.PassOrClear.PassBack"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24733.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="24730.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="24782.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="24782.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.PassOrClear.PassBack to Back.PlayTheBall.PassOrClear.PassBack.taken" source="Back.PlayTheBall.PassOrClear.PassBack" target="Back.PlayTheBall.PassOrClear.PassBack.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24782.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="24782.0" y="1006.0" curvePoint="false"/>
 <arcpath id="002" x="24975.0" y="1102.0" curvePoint="false"/>
 <arcpath id="003" x="24975.0" y="1156.0" curvePoint="false"/>
 <arcpath id="004" x="25397.0" y="1252.0" curvePoint="false"/>
 <arcpath id="005" x="25397.0" y="1275.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.PassOrClear.PassBack.taken to Back.PlayTheBall.start.PassBackToKeeper" source="Back.PlayTheBall.PassOrClear.PassBack.taken" target="Back.PlayTheBall.start.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25397.0" y="1275.0" curvePoint="false"/>
 <arcpath id="001" x="25397.0" y="1306.0" curvePoint="false"/>
 <arcpath id="002" x="25648.0" y="1402.0" curvePoint="false"/>
 <arcpath id="003" x="25648.0" y="1425.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.start.PassBackToKeeper to action.Back.PassBackToKeeper" source="Back.PlayTheBall.start.PassBackToKeeper" target="action.Back.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25648.0" y="1425.0" curvePoint="false"/>
 <arcpath id="001" x="25651.0" y="1456.0" curvePoint="false"/>
 <arcpath id="002" x="25475.0" y="1552.0" curvePoint="false"/>
 <arcpath id="003" x="25475.0" y="1606.0" curvePoint="false"/>
 <arcpath id="004" x="26084.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="26084.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.start.PassBackToKeeper to Back.PlayTheBall.PassBackToKeeper.running" source="Back.PlayTheBall.start.PassBackToKeeper" target="Back.PlayTheBall.PassBackToKeeper.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25648.0" y="1425.0" curvePoint="false"/>
 <arcpath id="001" x="25645.0" y="1456.0" curvePoint="false"/>
 <arcpath id="002" x="23115.0" y="1552.0" curvePoint="false"/>
 <arcpath id="003" x="23115.0" y="1606.0" curvePoint="false"/>
 <arcpath id="004" x="24022.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="24022.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="action.Back.PassBackToKeeper to Back.PlayTheBall.stop.PassBackToKeeper" source="action.Back.PassBackToKeeper" target="Back.PlayTheBall.stop.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26084.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="26087.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="24426.0" y="1852.0" curvePoint="false"/>
 <arcpath id="003" x="24423.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.PassBackToKeeper.running to Back.PlayTheBall.stop.PassBackToKeeper" source="Back.PlayTheBall.PassBackToKeeper.running" target="Back.PlayTheBall.stop.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24022.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="24022.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="24420.0" y="1852.0" curvePoint="false"/>
 <arcpath id="003" x="24423.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Back.PlayTheBall.stop.PassBackToKeeper" source="NOT_Back.DefHasBall" target="Back.PlayTheBall.stop.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5976.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5973.6" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="5973.6" y="1942.0" curvePoint="false"/>
 <arcpath id="003" x="24420.0" y="1942.0" curvePoint="false"/>
 <arcpath id="004" x="24420.0" y="1906.0" curvePoint="false"/>
 <arcpath id="005" x="24423.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.stop.PassBackToKeeper to Back.PlayTheBall.end" source="Back.PlayTheBall.stop.PassBackToKeeper" target="Back.PlayTheBall.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24423.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="24426.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="21955.0" y="2002.0" curvePoint="false"/>
 <arcpath id="003" x="21955.0" y="2056.0" curvePoint="false"/>
 <arcpath id="004" x="21956.0" y="2152.0" curvePoint="false"/>
 <arcpath id="005" x="21956.0" y="2206.0" curvePoint="false"/>
 <arcpath id="006" x="21955.0" y="2302.0" curvePoint="false"/>
 <arcpath id="007" x="21955.0" y="2356.0" curvePoint="false"/>
 <arcpath id="008" x="21955.0" y="2452.0" curvePoint="false"/>
 <arcpath id="009" x="21955.0" y="2506.0" curvePoint="false"/>
 <arcpath id="010" x="22077.0" y="2602.0" curvePoint="false"/>
 <arcpath id="011" x="22077.0" y="2656.0" curvePoint="false"/>
 <arcpath id="012" x="22147.0" y="2752.0" curvePoint="false"/>
 <arcpath id="013" x="22147.0" y="2806.0" curvePoint="false"/>
 <arcpath id="014" x="21891.0" y="2902.0" curvePoint="false"/>
 <arcpath id="015" x="21891.0" y="2956.0" curvePoint="false"/>
 <arcpath id="016" x="21990.0" y="3052.0" curvePoint="false"/>
 <arcpath id="017" x="21990.0" y="3106.0" curvePoint="false"/>
 <arcpath id="018" x="21815.0" y="3202.0" curvePoint="false"/>
 <arcpath id="019" x="21815.0" y="3256.0" curvePoint="false"/>
 <arcpath id="020" x="21913.0" y="3352.0" curvePoint="false"/>
 <arcpath id="021" x="21913.0" y="3406.0" curvePoint="false"/>
 <arcpath id="022" x="21944.0" y="3502.0" curvePoint="false"/>
 <arcpath id="023" x="21944.0" y="3556.0" curvePoint="false"/>
 <arcpath id="024" x="21776.0" y="3652.0" curvePoint="false"/>
 <arcpath id="025" x="21773.0" y="3675.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.stop.PassBackToKeeper to NOT_Back.DefHasBall" source="Back.PlayTheBall.stop.PassBackToKeeper" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24423.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="24420.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="24420.0" y="1942.0" curvePoint="false"/>
 <arcpath id="003" x="5973.6" y="1942.0" curvePoint="false"/>
 <arcpath id="004" x="5973.6" y="2002.0" curvePoint="false"/>
 <arcpath id="005" x="5976.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.begin to Back.PlayTheBall.PassOrClear.Clear" source="Back.PlayTheBall.begin" target="Back.PlayTheBall.PassOrClear.Clear"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24733.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="24736.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="25347.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="25347.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.PassOrClear.Clear to Back.PlayTheBall.PassOrClear.Clear.taken" source="Back.PlayTheBall.PassOrClear.Clear" target="Back.PlayTheBall.PassOrClear.Clear.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25347.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="25347.0" y="1006.0" curvePoint="false"/>
 <arcpath id="002" x="25495.0" y="1102.0" curvePoint="false"/>
 <arcpath id="003" x="25495.0" y="1156.0" curvePoint="false"/>
 <arcpath id="004" x="26234.0" y="1252.0" curvePoint="false"/>
 <arcpath id="005" x="26234.0" y="1275.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.PassOrClear.Clear.taken to Back.PlayTheBall.start.ClearBallUpfield" source="Back.PlayTheBall.PassOrClear.Clear.taken" target="Back.PlayTheBall.start.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26234.0" y="1275.0" curvePoint="false"/>
 <arcpath id="001" x="26234.0" y="1306.0" curvePoint="false"/>
 <arcpath id="002" x="26234.0" y="1402.0" curvePoint="false"/>
 <arcpath id="003" x="26234.0" y="1425.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.start.ClearBallUpfield to action.Back.ClearBallUpfield" source="Back.PlayTheBall.start.ClearBallUpfield" target="action.Back.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26234.0" y="1425.0" curvePoint="false"/>
 <arcpath id="001" x="26237.0" y="1456.0" curvePoint="false"/>
 <arcpath id="002" x="27015.0" y="1552.0" curvePoint="false"/>
 <arcpath id="003" x="27015.0" y="1606.0" curvePoint="false"/>
 <arcpath id="004" x="27033.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="27033.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.start.ClearBallUpfield to Back.PlayTheBall.ClearBallUpfield.running" source="Back.PlayTheBall.start.ClearBallUpfield" target="Back.PlayTheBall.ClearBallUpfield.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26234.0" y="1425.0" curvePoint="false"/>
 <arcpath id="001" x="26231.0" y="1456.0" curvePoint="false"/>
 <arcpath id="002" x="24115.0" y="1552.0" curvePoint="false"/>
 <arcpath id="003" x="24115.0" y="1606.0" curvePoint="false"/>
 <arcpath id="004" x="24653.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="24653.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="action.Back.ClearBallUpfield to Back.PlayTheBall.stop.ClearBallUpfield" source="action.Back.ClearBallUpfield" target="Back.PlayTheBall.stop.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="27033.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="27045.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="25016.0" y="1852.0" curvePoint="false"/>
 <arcpath id="003" x="25013.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.ClearBallUpfield.running to Back.PlayTheBall.stop.ClearBallUpfield" source="Back.PlayTheBall.ClearBallUpfield.running" target="Back.PlayTheBall.stop.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24653.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="24656.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="25010.0" y="1852.0" curvePoint="false"/>
 <arcpath id="003" x="25013.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to Back.PlayTheBall.stop.ClearBallUpfield" source="BallInOffGoal" target="Back.PlayTheBall.stop.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8123.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="8129.0" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="25010.0" y="1906.0" curvePoint="false"/>
 <arcpath id="003" x="25013.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.stop.ClearBallUpfield to Back.PlayTheBall.after.ClearBallUpfield" source="Back.PlayTheBall.stop.ClearBallUpfield" target="Back.PlayTheBall.after.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25013.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="25016.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="21655.0" y="2002.0" curvePoint="false"/>
 <arcpath id="003" x="21655.0" y="2056.0" curvePoint="false"/>
 <arcpath id="004" x="21656.0" y="2152.0" curvePoint="false"/>
 <arcpath id="005" x="21653.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.stop.ClearBallUpfield to BallInOffGoal" source="Back.PlayTheBall.stop.ClearBallUpfield" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25013.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="25010.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="8129.0" y="2002.0" curvePoint="false"/>
 <arcpath id="003" x="8123.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="action.Back.ClearBallUpfield to Back.PlayTheBall.stop.ClearBallUpfield_2" source="action.Back.ClearBallUpfield" target="Back.PlayTheBall.stop.ClearBallUpfield_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="27033.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="27039.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="24088.0" y="1852.0" curvePoint="false"/>
 <arcpath id="003" x="24085.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.ClearBallUpfield.running to Back.PlayTheBall.stop.ClearBallUpfield_2" source="Back.PlayTheBall.ClearBallUpfield.running" target="Back.PlayTheBall.stop.ClearBallUpfield_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24653.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="24650.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="24082.0" y="1852.0" curvePoint="false"/>
 <arcpath id="003" x="24085.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Back.PlayTheBall.stop.ClearBallUpfield_2" source="NOT_Back.DefHasBall" target="Back.PlayTheBall.stop.ClearBallUpfield_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5976.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5968.8" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="24082.0" y="1906.0" curvePoint="false"/>
 <arcpath id="003" x="24085.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.stop.ClearBallUpfield_2 to Back.PlayTheBall.after.ClearBallUpfield" source="Back.PlayTheBall.stop.ClearBallUpfield_2" target="Back.PlayTheBall.after.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24085.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="24088.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="21235.0" y="2002.0" curvePoint="false"/>
 <arcpath id="003" x="21235.0" y="2056.0" curvePoint="false"/>
 <arcpath id="004" x="21650.0" y="2152.0" curvePoint="false"/>
 <arcpath id="005" x="21653.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.stop.ClearBallUpfield_2 to NOT_Back.DefHasBall" source="Back.PlayTheBall.stop.ClearBallUpfield_2" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24085.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="24082.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="5968.8" y="2002.0" curvePoint="false"/>
 <arcpath id="003" x="5976.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.after.ClearBallUpfield to Back.PlayTheBall.call.ReleaseBall" source="Back.PlayTheBall.after.ClearBallUpfield" target="Back.PlayTheBall.call.ReleaseBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="21653.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="21653.0" y="2206.0" curvePoint="false"/>
 <arcpath id="002" x="21653.0" y="2302.0" curvePoint="false"/>
 <arcpath id="003" x="21653.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.call.ReleaseBall to task.Back.ReleaseBall" source="Back.PlayTheBall.call.ReleaseBall" target="task.Back.ReleaseBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="21653.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="21650.0" y="2356.0" curvePoint="false"/>
 <arcpath id="002" x="20175.0" y="2452.0" curvePoint="false"/>
 <arcpath id="003" x="20175.0" y="2506.0" curvePoint="false"/>
 <arcpath id="004" x="20193.0" y="2602.0" curvePoint="false"/>
 <arcpath id="005" x="20193.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.call.ReleaseBall to Back.ReleaseBall.begin" source="Back.PlayTheBall.call.ReleaseBall" target="Back.ReleaseBall.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="21653.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="21656.0" y="2356.0" curvePoint="false"/>
 <arcpath id="002" x="21875.0" y="2452.0" curvePoint="false"/>
 <arcpath id="003" x="21875.0" y="2506.0" curvePoint="false"/>
 <arcpath id="004" x="21893.0" y="2602.0" curvePoint="false"/>
 <arcpath id="005" x="21893.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="Back.ReleaseBall.begin to Back.ReleaseBall.start.LetBallGo" source="Back.ReleaseBall.begin" target="Back.ReleaseBall.start.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="21893.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="21893.0" y="2656.0" curvePoint="false"/>
 <arcpath id="002" x="21893.0" y="2752.0" curvePoint="false"/>
 <arcpath id="003" x="21893.0" y="2775.0" curvePoint="false"/>
</arc>
<arc id="Back.ReleaseBall.start.LetBallGo to action.Back.LetBallGo" source="Back.ReleaseBall.start.LetBallGo" target="action.Back.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="21893.0" y="2775.0" curvePoint="false"/>
 <arcpath id="001" x="21896.0" y="2806.0" curvePoint="false"/>
 <arcpath id="002" x="22013.0" y="2902.0" curvePoint="false"/>
 <arcpath id="003" x="22013.0" y="2925.0" curvePoint="false"/>
</arc>
<arc id="Back.ReleaseBall.start.LetBallGo to Back.ReleaseBall.LetBallGo.running" source="Back.ReleaseBall.start.LetBallGo" target="Back.ReleaseBall.LetBallGo.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="21893.0" y="2775.0" curvePoint="false"/>
 <arcpath id="001" x="21890.0" y="2806.0" curvePoint="false"/>
 <arcpath id="002" x="21613.0" y="2902.0" curvePoint="false"/>
 <arcpath id="003" x="21613.0" y="2925.0" curvePoint="false"/>
</arc>
<arc id="action.Back.LetBallGo to Back.ReleaseBall.stop.LetBallGo" source="action.Back.LetBallGo" target="Back.ReleaseBall.stop.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="22013.0" y="2925.0" curvePoint="false"/>
 <arcpath id="001" x="22016.0" y="2956.0" curvePoint="false"/>
 <arcpath id="002" x="21739.0" y="3052.0" curvePoint="false"/>
 <arcpath id="003" x="21733.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="Back.ReleaseBall.LetBallGo.running to Back.ReleaseBall.stop.LetBallGo" source="Back.ReleaseBall.LetBallGo.running" target="Back.ReleaseBall.stop.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="21613.0" y="2925.0" curvePoint="false"/>
 <arcpath id="001" x="21613.0" y="2956.0" curvePoint="false"/>
 <arcpath id="002" x="21733.0" y="3052.0" curvePoint="false"/>
 <arcpath id="003" x="21733.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Back.ReleaseBall.stop.LetBallGo" source="NOT_Back.DefHasBall" target="Back.ReleaseBall.stop.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5976.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5964.0" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="405.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="405.0" y="2206.0" curvePoint="false"/>
 <arcpath id="004" x="405.0" y="2302.0" curvePoint="false"/>
 <arcpath id="005" x="405.0" y="2356.0" curvePoint="false"/>
 <arcpath id="006" x="405.0" y="2452.0" curvePoint="false"/>
 <arcpath id="007" x="405.0" y="2506.0" curvePoint="false"/>
 <arcpath id="008" x="405.0" y="2602.0" curvePoint="false"/>
 <arcpath id="009" x="405.0" y="2656.0" curvePoint="false"/>
 <arcpath id="010" x="405.0" y="2752.0" curvePoint="false"/>
 <arcpath id="011" x="405.0" y="2806.0" curvePoint="false"/>
 <arcpath id="012" x="1905.0" y="2902.0" curvePoint="false"/>
 <arcpath id="013" x="1905.0" y="2956.0" curvePoint="false"/>
 <arcpath id="014" x="21727.0" y="3052.0" curvePoint="false"/>
 <arcpath id="015" x="21733.0" y="3075.0" curvePoint="false"/>
</arc>
<arc id="Back.ReleaseBall.stop.LetBallGo to Back.ReleaseBall.end" source="Back.ReleaseBall.stop.LetBallGo" target="Back.ReleaseBall.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="21733.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="21733.0" y="3106.0" curvePoint="false"/>
 <arcpath id="002" x="21715.0" y="3202.0" curvePoint="false"/>
 <arcpath id="003" x="21715.0" y="3256.0" curvePoint="false"/>
 <arcpath id="004" x="21733.0" y="3352.0" curvePoint="false"/>
 <arcpath id="005" x="21733.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="Back.ReleaseBall.stop.LetBallGo to NOT_Back.DefHasBall" source="Back.ReleaseBall.stop.LetBallGo" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="21733.0" y="3075.0" curvePoint="false"/>
 <arcpath id="001" x="21727.0" y="3052.0" curvePoint="false"/>
 <arcpath id="002" x="1905.0" y="2956.0" curvePoint="false"/>
 <arcpath id="003" x="1905.0" y="2902.0" curvePoint="false"/>
 <arcpath id="004" x="405.0" y="2806.0" curvePoint="false"/>
 <arcpath id="005" x="405.0" y="2752.0" curvePoint="false"/>
 <arcpath id="006" x="405.0" y="2656.0" curvePoint="false"/>
 <arcpath id="007" x="405.0" y="2602.0" curvePoint="false"/>
 <arcpath id="008" x="405.0" y="2506.0" curvePoint="false"/>
 <arcpath id="009" x="405.0" y="2452.0" curvePoint="false"/>
 <arcpath id="010" x="405.0" y="2356.0" curvePoint="false"/>
 <arcpath id="011" x="405.0" y="2302.0" curvePoint="false"/>
 <arcpath id="012" x="405.0" y="2206.0" curvePoint="false"/>
 <arcpath id="013" x="405.0" y="2152.0" curvePoint="false"/>
 <arcpath id="014" x="5964.0" y="2056.0" curvePoint="false"/>
 <arcpath id="015" x="5976.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Back.ReleaseBall.end to Back.ReleaseBall.finish" source="Back.ReleaseBall.end" target="Back.ReleaseBall.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="21733.0" y="3375.0" curvePoint="false"/>
 <arcpath id="001" x="21733.0" y="3406.0" curvePoint="false"/>
 <arcpath id="002" x="21750.0" y="3502.0" curvePoint="false"/>
 <arcpath id="003" x="21753.0" y="3525.0" curvePoint="false"/>
</arc>
<arc id="task.Back.ReleaseBall to Back.ReleaseBall.finish" source="task.Back.ReleaseBall" target="Back.ReleaseBall.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="20193.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="20193.0" y="2656.0" curvePoint="false"/>
 <arcpath id="002" x="20175.0" y="2752.0" curvePoint="false"/>
 <arcpath id="003" x="20175.0" y="2806.0" curvePoint="false"/>
 <arcpath id="004" x="21881.0" y="2902.0" curvePoint="false"/>
 <arcpath id="005" x="21881.0" y="2956.0" curvePoint="false"/>
 <arcpath id="006" x="21980.0" y="3052.0" curvePoint="false"/>
 <arcpath id="007" x="21980.0" y="3106.0" curvePoint="false"/>
 <arcpath id="008" x="21775.0" y="3202.0" curvePoint="false"/>
 <arcpath id="009" x="21775.0" y="3256.0" curvePoint="false"/>
 <arcpath id="010" x="21903.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="21903.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="21756.0" y="3502.0" curvePoint="false"/>
 <arcpath id="013" x="21753.0" y="3525.0" curvePoint="false"/>
</arc>
<arc id="Back.ReleaseBall.finish to Back.PlayTheBall.end" source="Back.ReleaseBall.finish" target="Back.PlayTheBall.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="21753.0" y="3525.0" curvePoint="false"/>
 <arcpath id="001" x="21753.0" y="3556.0" curvePoint="false"/>
 <arcpath id="002" x="21770.0" y="3652.0" curvePoint="false"/>
 <arcpath id="003" x="21773.0" y="3675.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.end to Back.PlayTheBall.finish" source="Back.PlayTheBall.end" target="Back.PlayTheBall.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="21773.0" y="3675.0" curvePoint="false"/>
 <arcpath id="001" x="21773.0" y="3706.0" curvePoint="false"/>
 <arcpath id="002" x="21807.0" y="3802.0" curvePoint="false"/>
 <arcpath id="003" x="21813.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="task.Back.PlayTheBall to Back.PlayTheBall.finish" source="task.Back.PlayTheBall" target="Back.PlayTheBall.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="20193.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="20193.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="19995.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="19995.0" y="1006.0" curvePoint="false"/>
 <arcpath id="004" x="20155.0" y="1102.0" curvePoint="false"/>
 <arcpath id="005" x="20155.0" y="1156.0" curvePoint="false"/>
 <arcpath id="006" x="20429.0" y="1252.0" curvePoint="false"/>
 <arcpath id="007" x="20429.0" y="1306.0" curvePoint="false"/>
 <arcpath id="008" x="20155.0" y="1402.0" curvePoint="false"/>
 <arcpath id="009" x="20155.0" y="1456.0" curvePoint="false"/>
 <arcpath id="010" x="20155.0" y="1552.0" curvePoint="false"/>
 <arcpath id="011" x="20155.0" y="1606.0" curvePoint="false"/>
 <arcpath id="012" x="20155.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="20155.0" y="1756.0" curvePoint="false"/>
 <arcpath id="014" x="20155.0" y="1852.0" curvePoint="false"/>
 <arcpath id="015" x="20155.0" y="1906.0" curvePoint="false"/>
 <arcpath id="016" x="21995.0" y="2002.0" curvePoint="false"/>
 <arcpath id="017" x="21995.0" y="2056.0" curvePoint="false"/>
 <arcpath id="018" x="21995.0" y="2152.0" curvePoint="false"/>
 <arcpath id="019" x="21995.0" y="2206.0" curvePoint="false"/>
 <arcpath id="020" x="21995.0" y="2302.0" curvePoint="false"/>
 <arcpath id="021" x="21995.0" y="2356.0" curvePoint="false"/>
 <arcpath id="022" x="21995.0" y="2452.0" curvePoint="false"/>
 <arcpath id="023" x="21995.0" y="2506.0" curvePoint="false"/>
 <arcpath id="024" x="22087.0" y="2602.0" curvePoint="false"/>
 <arcpath id="025" x="22087.0" y="2656.0" curvePoint="false"/>
 <arcpath id="026" x="22157.0" y="2752.0" curvePoint="false"/>
 <arcpath id="027" x="22157.0" y="2806.0" curvePoint="false"/>
 <arcpath id="028" x="21901.0" y="2902.0" curvePoint="false"/>
 <arcpath id="029" x="21901.0" y="2956.0" curvePoint="false"/>
 <arcpath id="030" x="22000.0" y="3052.0" curvePoint="false"/>
 <arcpath id="031" x="22000.0" y="3106.0" curvePoint="false"/>
 <arcpath id="032" x="21855.0" y="3202.0" curvePoint="false"/>
 <arcpath id="033" x="21855.0" y="3256.0" curvePoint="false"/>
 <arcpath id="034" x="21923.0" y="3352.0" curvePoint="false"/>
 <arcpath id="035" x="21923.0" y="3406.0" curvePoint="false"/>
 <arcpath id="036" x="21954.0" y="3502.0" curvePoint="false"/>
 <arcpath id="037" x="21954.0" y="3556.0" curvePoint="false"/>
 <arcpath id="038" x="21943.0" y="3652.0" curvePoint="false"/>
 <arcpath id="039" x="21943.0" y="3706.0" curvePoint="false"/>
 <arcpath id="040" x="21813.0" y="3802.0" curvePoint="false"/>
 <arcpath id="041" x="21813.0" y="3825.0" curvePoint="false"/>
</arc>
<arc id="Back.PlayTheBall.finish to Back.DefenderTask.begin" source="Back.PlayTheBall.finish" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="21813.0" y="3825.0" curvePoint="false"/>
 <arcpath id="001" x="21819.0" y="3802.0" curvePoint="false"/>
 <arcpath id="002" x="31205.0" y="3706.0" curvePoint="false"/>
 <arcpath id="003" x="31205.0" y="3652.0" curvePoint="false"/>
 <arcpath id="004" x="31205.0" y="3556.0" curvePoint="false"/>
 <arcpath id="005" x="31205.0" y="3502.0" curvePoint="false"/>
 <arcpath id="006" x="31205.0" y="3406.0" curvePoint="false"/>
 <arcpath id="007" x="31205.0" y="3352.0" curvePoint="false"/>
 <arcpath id="008" x="31205.0" y="3256.0" curvePoint="false"/>
 <arcpath id="009" x="31205.0" y="3202.0" curvePoint="false"/>
 <arcpath id="010" x="31205.0" y="3106.0" curvePoint="false"/>
 <arcpath id="011" x="31205.0" y="3052.0" curvePoint="false"/>
 <arcpath id="012" x="31205.0" y="2956.0" curvePoint="false"/>
 <arcpath id="013" x="31205.0" y="2902.0" curvePoint="false"/>
 <arcpath id="014" x="31205.0" y="2806.0" curvePoint="false"/>
 <arcpath id="015" x="31205.0" y="2752.0" curvePoint="false"/>
 <arcpath id="016" x="31205.0" y="2656.0" curvePoint="false"/>
 <arcpath id="017" x="31205.0" y="2602.0" curvePoint="false"/>
 <arcpath id="018" x="31205.0" y="2506.0" curvePoint="false"/>
 <arcpath id="019" x="31205.0" y="2452.0" curvePoint="false"/>
 <arcpath id="020" x="31205.0" y="2356.0" curvePoint="false"/>
 <arcpath id="021" x="31205.0" y="2302.0" curvePoint="false"/>
 <arcpath id="022" x="31205.0" y="2206.0" curvePoint="false"/>
 <arcpath id="023" x="31205.0" y="2152.0" curvePoint="false"/>
 <arcpath id="024" x="31205.0" y="2056.0" curvePoint="false"/>
 <arcpath id="025" x="31205.0" y="2002.0" curvePoint="false"/>
 <arcpath id="026" x="31205.0" y="1906.0" curvePoint="false"/>
 <arcpath id="027" x="31205.0" y="1852.0" curvePoint="false"/>
 <arcpath id="028" x="31205.0" y="1756.0" curvePoint="false"/>
 <arcpath id="029" x="31205.0" y="1702.0" curvePoint="false"/>
 <arcpath id="030" x="31205.0" y="1606.0" curvePoint="false"/>
 <arcpath id="031" x="31205.0" y="1552.0" curvePoint="false"/>
 <arcpath id="032" x="31205.0" y="1456.0" curvePoint="false"/>
 <arcpath id="033" x="31205.0" y="1402.0" curvePoint="false"/>
 <arcpath id="034" x="31205.0" y="1306.0" curvePoint="false"/>
 <arcpath id="035" x="31205.0" y="1252.0" curvePoint="false"/>
 <arcpath id="036" x="31205.0" y="1156.0" curvePoint="false"/>
 <arcpath id="037" x="31205.0" y="1102.0" curvePoint="false"/>
 <arcpath id="038" x="31205.0" y="1006.0" curvePoint="false"/>
 <arcpath id="039" x="31205.0" y="952.0" curvePoint="false"/>
 <arcpath id="040" x="31205.0" y="856.0" curvePoint="false"/>
 <arcpath id="041" x="31205.0" y="802.0" curvePoint="false"/>
 <arcpath id="042" x="31205.0" y="706.0" curvePoint="false"/>
 <arcpath id="043" x="31205.0" y="652.0" curvePoint="false"/>
 <arcpath id="044" x="31205.0" y="556.0" curvePoint="false"/>
 <arcpath id="045" x="31205.0" y="502.0" curvePoint="false"/>
 <arcpath id="046" x="31205.0" y="406.0" curvePoint="false"/>
 <arcpath id="047" x="31205.0" y="352.0" curvePoint="false"/>
 <arcpath id="048" x="31205.0" y="256.0" curvePoint="false"/>
 <arcpath id="049" x="31205.0" y="202.0" curvePoint="false"/>
 <arcpath id="050" x="31205.0" y="130.0" curvePoint="false"/>
 <arcpath id="051" x="25345.0" y="130.0" curvePoint="false"/>
 <arcpath id="052" x="25345.0" y="106.0" curvePoint="false"/>
 <arcpath id="053" x="25333.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.begin to Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" source="Back.DefenderTask.begin" target="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25333.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="25323.666666666668" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="25635.0" y="202.0" curvePoint="false"/>
 <arcpath id="003" x="25635.0" y="256.0" curvePoint="false"/>
 <arcpath id="004" x="25653.0" y="352.0" curvePoint="false"/>
 <arcpath id="005" x="25653.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" source="NOT_Back.DefHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5976.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5978.4" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="5978.4" y="1954.0" curvePoint="false"/>
 <arcpath id="003" x="26331.0" y="1954.0" curvePoint="false"/>
 <arcpath id="004" x="26331.0" y="1906.0" curvePoint="false"/>
 <arcpath id="005" x="26331.0" y="1852.0" curvePoint="false"/>
 <arcpath id="006" x="26331.0" y="1768.0" curvePoint="false"/>
 <arcpath id="007" x="27259.0" y="1768.0" curvePoint="false"/>
 <arcpath id="008" x="27259.0" y="1756.0" curvePoint="false"/>
 <arcpath id="009" x="27259.0" y="1702.0" curvePoint="false"/>
 <arcpath id="010" x="27055.0" y="1606.0" curvePoint="false"/>
 <arcpath id="011" x="27055.0" y="1552.0" curvePoint="false"/>
 <arcpath id="012" x="27295.0" y="1456.0" curvePoint="false"/>
 <arcpath id="013" x="27295.0" y="1402.0" curvePoint="false"/>
 <arcpath id="014" x="27295.0" y="1306.0" curvePoint="false"/>
 <arcpath id="015" x="27295.0" y="1252.0" curvePoint="false"/>
 <arcpath id="016" x="25635.0" y="1156.0" curvePoint="false"/>
 <arcpath id="017" x="25635.0" y="1102.0" curvePoint="false"/>
 <arcpath id="018" x="25615.0" y="1006.0" curvePoint="false"/>
 <arcpath id="019" x="25615.0" y="952.0" curvePoint="false"/>
 <arcpath id="020" x="25370.0" y="856.0" curvePoint="false"/>
 <arcpath id="021" x="25370.0" y="802.0" curvePoint="false"/>
 <arcpath id="022" x="25652.0" y="706.0" curvePoint="false"/>
 <arcpath id="023" x="25652.0" y="652.0" curvePoint="false"/>
 <arcpath id="024" x="25722.0" y="556.0" curvePoint="false"/>
 <arcpath id="025" x="25722.0" y="502.0" curvePoint="false"/>
 <arcpath id="026" x="25653.0" y="406.0" curvePoint="false"/>
 <arcpath id="027" x="25653.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" source="Keeper.GKHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6163.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6166.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="6166.0" y="2372.0" curvePoint="false"/>
 <arcpath id="003" x="25821.0" y="2372.0" curvePoint="false"/>
 <arcpath id="004" x="25821.0" y="2356.0" curvePoint="false"/>
 <arcpath id="005" x="25821.0" y="2302.0" curvePoint="false"/>
 <arcpath id="006" x="25495.0" y="2206.0" curvePoint="false"/>
 <arcpath id="007" x="25495.0" y="2152.0" curvePoint="false"/>
 <arcpath id="008" x="25015.0" y="2056.0" curvePoint="false"/>
 <arcpath id="009" x="25015.0" y="2002.0" curvePoint="false"/>
 <arcpath id="010" x="24729.0" y="1906.0" curvePoint="false"/>
 <arcpath id="011" x="24729.0" y="1852.0" curvePoint="false"/>
 <arcpath id="012" x="24349.0" y="1756.0" curvePoint="false"/>
 <arcpath id="013" x="24349.0" y="1702.0" curvePoint="false"/>
 <arcpath id="014" x="23235.0" y="1606.0" curvePoint="false"/>
 <arcpath id="015" x="23235.0" y="1552.0" curvePoint="false"/>
 <arcpath id="016" x="22455.0" y="1456.0" curvePoint="false"/>
 <arcpath id="017" x="22455.0" y="1402.0" curvePoint="false"/>
 <arcpath id="018" x="22455.0" y="1306.0" curvePoint="false"/>
 <arcpath id="019" x="22455.0" y="1252.0" curvePoint="false"/>
 <arcpath id="020" x="22455.0" y="1156.0" curvePoint="false"/>
 <arcpath id="021" x="22455.0" y="1102.0" curvePoint="false"/>
 <arcpath id="022" x="22704.0" y="1006.0" curvePoint="false"/>
 <arcpath id="023" x="22704.0" y="952.0" curvePoint="false"/>
 <arcpath id="024" x="22690.0" y="856.0" curvePoint="false"/>
 <arcpath id="025" x="22690.0" y="802.0" curvePoint="false"/>
 <arcpath id="026" x="24621.0" y="706.0" curvePoint="false"/>
 <arcpath id="027" x="24621.0" y="652.0" curvePoint="false"/>
 <arcpath id="028" x="24649.0" y="556.0" curvePoint="false"/>
 <arcpath id="029" x="24649.0" y="502.0" curvePoint="false"/>
 <arcpath id="030" x="25647.0" y="406.0" curvePoint="false"/>
 <arcpath id="031" x="25653.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall to Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held" source="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25653.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="25659.0" y="406.0" curvePoint="false"/>
 <arcpath id="002" x="26433.0" y="502.0" curvePoint="false"/>
 <arcpath id="003" x="26433.0" y="525.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall to NOT_Back.DefHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25653.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="25653.0" y="406.0" curvePoint="false"/>
 <arcpath id="002" x="25722.0" y="502.0" curvePoint="false"/>
 <arcpath id="003" x="25722.0" y="556.0" curvePoint="false"/>
 <arcpath id="004" x="25652.0" y="652.0" curvePoint="false"/>
 <arcpath id="005" x="25652.0" y="706.0" curvePoint="false"/>
 <arcpath id="006" x="25370.0" y="802.0" curvePoint="false"/>
 <arcpath id="007" x="25370.0" y="856.0" curvePoint="false"/>
 <arcpath id="008" x="25615.0" y="952.0" curvePoint="false"/>
 <arcpath id="009" x="25615.0" y="1006.0" curvePoint="false"/>
 <arcpath id="010" x="25635.0" y="1102.0" curvePoint="false"/>
 <arcpath id="011" x="25635.0" y="1156.0" curvePoint="false"/>
 <arcpath id="012" x="27295.0" y="1252.0" curvePoint="false"/>
 <arcpath id="013" x="27295.0" y="1306.0" curvePoint="false"/>
 <arcpath id="014" x="27295.0" y="1402.0" curvePoint="false"/>
 <arcpath id="015" x="27295.0" y="1456.0" curvePoint="false"/>
 <arcpath id="016" x="27055.0" y="1552.0" curvePoint="false"/>
 <arcpath id="017" x="27055.0" y="1606.0" curvePoint="false"/>
 <arcpath id="018" x="27259.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="27259.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="27259.0" y="1768.0" curvePoint="false"/>
 <arcpath id="021" x="26331.0" y="1768.0" curvePoint="false"/>
 <arcpath id="022" x="26331.0" y="1852.0" curvePoint="false"/>
 <arcpath id="023" x="26331.0" y="1906.0" curvePoint="false"/>
 <arcpath id="024" x="26331.0" y="1954.0" curvePoint="false"/>
 <arcpath id="025" x="5978.4" y="1954.0" curvePoint="false"/>
 <arcpath id="026" x="5978.4" y="2002.0" curvePoint="false"/>
 <arcpath id="027" x="5976.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall to Keeper.GKHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25653.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="25647.0" y="406.0" curvePoint="false"/>
 <arcpath id="002" x="24649.0" y="502.0" curvePoint="false"/>
 <arcpath id="003" x="24649.0" y="556.0" curvePoint="false"/>
 <arcpath id="004" x="24621.0" y="652.0" curvePoint="false"/>
 <arcpath id="005" x="24621.0" y="706.0" curvePoint="false"/>
 <arcpath id="006" x="22690.0" y="802.0" curvePoint="false"/>
 <arcpath id="007" x="22690.0" y="856.0" curvePoint="false"/>
 <arcpath id="008" x="22704.0" y="952.0" curvePoint="false"/>
 <arcpath id="009" x="22704.0" y="1006.0" curvePoint="false"/>
 <arcpath id="010" x="22455.0" y="1102.0" curvePoint="false"/>
 <arcpath id="011" x="22455.0" y="1156.0" curvePoint="false"/>
 <arcpath id="012" x="22455.0" y="1252.0" curvePoint="false"/>
 <arcpath id="013" x="22455.0" y="1306.0" curvePoint="false"/>
 <arcpath id="014" x="22455.0" y="1402.0" curvePoint="false"/>
 <arcpath id="015" x="22455.0" y="1456.0" curvePoint="false"/>
 <arcpath id="016" x="23235.0" y="1552.0" curvePoint="false"/>
 <arcpath id="017" x="23235.0" y="1606.0" curvePoint="false"/>
 <arcpath id="018" x="24349.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="24349.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="24729.0" y="1852.0" curvePoint="false"/>
 <arcpath id="021" x="24729.0" y="1906.0" curvePoint="false"/>
 <arcpath id="022" x="25015.0" y="2002.0" curvePoint="false"/>
 <arcpath id="023" x="25015.0" y="2056.0" curvePoint="false"/>
 <arcpath id="024" x="25495.0" y="2152.0" curvePoint="false"/>
 <arcpath id="025" x="25495.0" y="2206.0" curvePoint="false"/>
 <arcpath id="026" x="25821.0" y="2302.0" curvePoint="false"/>
 <arcpath id="027" x="25821.0" y="2356.0" curvePoint="false"/>
 <arcpath id="028" x="25821.0" y="2372.0" curvePoint="false"/>
 <arcpath id="029" x="6166.0" y="2372.0" curvePoint="false"/>
 <arcpath id="030" x="6166.0" y="2452.0" curvePoint="false"/>
 <arcpath id="031" x="6163.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held to Back.DefenderTask.start.GetOpen" source="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held" target="Back.DefenderTask.start.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26433.0" y="525.0" curvePoint="false"/>
 <arcpath id="001" x="26433.0" y="556.0" curvePoint="false"/>
 <arcpath id="002" x="26313.0" y="652.0" curvePoint="false"/>
 <arcpath id="003" x="26313.0" y="675.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.start.GetOpen to action.Back.GetOpen" source="Back.DefenderTask.start.GetOpen" target="action.Back.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26313.0" y="675.0" curvePoint="false"/>
 <arcpath id="001" x="26310.0" y="706.0" curvePoint="false"/>
 <arcpath id="002" x="26173.0" y="802.0" curvePoint="false"/>
 <arcpath id="003" x="26173.0" y="825.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.start.GetOpen to Back.DefenderTask.GetOpen.running" source="Back.DefenderTask.start.GetOpen" target="Back.DefenderTask.GetOpen.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26313.0" y="675.0" curvePoint="false"/>
 <arcpath id="001" x="26316.0" y="706.0" curvePoint="false"/>
 <arcpath id="002" x="29653.0" y="802.0" curvePoint="false"/>
 <arcpath id="003" x="29653.0" y="825.0" curvePoint="false"/>
</arc>
<arc id="action.Back.GetOpen to Back.DefenderTask.stop.GetOpen" source="action.Back.GetOpen" target="Back.DefenderTask.stop.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26173.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="26176.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="29647.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="29653.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.GetOpen.running to Back.DefenderTask.stop.GetOpen" source="Back.DefenderTask.GetOpen.running" target="Back.DefenderTask.stop.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="29653.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="29653.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="29653.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="29653.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Back.DefenderTask.stop.GetOpen" source="NOT_Keeper.GKHasBall" target="Back.DefenderTask.stop.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6335.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="6335.0" y="2392.0" curvePoint="false"/>
 <arcpath id="003" x="28155.0" y="2392.0" curvePoint="false"/>
 <arcpath id="004" x="28155.0" y="2356.0" curvePoint="false"/>
 <arcpath id="005" x="28155.0" y="2302.0" curvePoint="false"/>
 <arcpath id="006" x="28155.0" y="2206.0" curvePoint="false"/>
 <arcpath id="007" x="28155.0" y="2152.0" curvePoint="false"/>
 <arcpath id="008" x="28155.0" y="2056.0" curvePoint="false"/>
 <arcpath id="009" x="28155.0" y="2002.0" curvePoint="false"/>
 <arcpath id="010" x="28715.0" y="1906.0" curvePoint="false"/>
 <arcpath id="011" x="28715.0" y="1852.0" curvePoint="false"/>
 <arcpath id="012" x="28715.0" y="1756.0" curvePoint="false"/>
 <arcpath id="013" x="28715.0" y="1702.0" curvePoint="false"/>
 <arcpath id="014" x="29175.0" y="1606.0" curvePoint="false"/>
 <arcpath id="015" x="29175.0" y="1552.0" curvePoint="false"/>
 <arcpath id="016" x="29175.0" y="1456.0" curvePoint="false"/>
 <arcpath id="017" x="29175.0" y="1402.0" curvePoint="false"/>
 <arcpath id="018" x="29175.0" y="1306.0" curvePoint="false"/>
 <arcpath id="019" x="29175.0" y="1252.0" curvePoint="false"/>
 <arcpath id="020" x="29175.0" y="1156.0" curvePoint="false"/>
 <arcpath id="021" x="29175.0" y="1102.0" curvePoint="false"/>
 <arcpath id="022" x="29653.0" y="1006.0" curvePoint="false"/>
 <arcpath id="023" x="29653.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.stop.GetOpen to Back.DefenderTask.begin" source="Back.DefenderTask.stop.GetOpen" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="29653.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="29659.0" y="952.0" curvePoint="false"/>
 <arcpath id="002" x="29914.0" y="856.0" curvePoint="false"/>
 <arcpath id="003" x="29914.0" y="802.0" curvePoint="false"/>
 <arcpath id="004" x="29914.0" y="706.0" curvePoint="false"/>
 <arcpath id="005" x="29914.0" y="652.0" curvePoint="false"/>
 <arcpath id="006" x="29914.0" y="556.0" curvePoint="false"/>
 <arcpath id="007" x="29914.0" y="502.0" curvePoint="false"/>
 <arcpath id="008" x="29914.0" y="406.0" curvePoint="false"/>
 <arcpath id="009" x="29914.0" y="352.0" curvePoint="false"/>
 <arcpath id="010" x="29914.0" y="256.0" curvePoint="false"/>
 <arcpath id="011" x="29914.0" y="202.0" curvePoint="false"/>
 <arcpath id="012" x="29914.0" y="110.0" curvePoint="false"/>
 <arcpath id="013" x="25331.666666666668" y="110.0" curvePoint="false"/>
 <arcpath id="014" x="25331.666666666668" y="106.0" curvePoint="false"/>
 <arcpath id="015" x="25333.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.stop.GetOpen to NOT_Keeper.GKHasBall" source="Back.DefenderTask.stop.GetOpen" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="29653.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="29653.0" y="1006.0" curvePoint="false"/>
 <arcpath id="002" x="29175.0" y="1102.0" curvePoint="false"/>
 <arcpath id="003" x="29175.0" y="1156.0" curvePoint="false"/>
 <arcpath id="004" x="29175.0" y="1252.0" curvePoint="false"/>
 <arcpath id="005" x="29175.0" y="1306.0" curvePoint="false"/>
 <arcpath id="006" x="29175.0" y="1402.0" curvePoint="false"/>
 <arcpath id="007" x="29175.0" y="1456.0" curvePoint="false"/>
 <arcpath id="008" x="29175.0" y="1552.0" curvePoint="false"/>
 <arcpath id="009" x="29175.0" y="1606.0" curvePoint="false"/>
 <arcpath id="010" x="28715.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="28715.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="28715.0" y="1852.0" curvePoint="false"/>
 <arcpath id="013" x="28715.0" y="1906.0" curvePoint="false"/>
 <arcpath id="014" x="28155.0" y="2002.0" curvePoint="false"/>
 <arcpath id="015" x="28155.0" y="2056.0" curvePoint="false"/>
 <arcpath id="016" x="28155.0" y="2152.0" curvePoint="false"/>
 <arcpath id="017" x="28155.0" y="2206.0" curvePoint="false"/>
 <arcpath id="018" x="28155.0" y="2302.0" curvePoint="false"/>
 <arcpath id="019" x="28155.0" y="2356.0" curvePoint="false"/>
 <arcpath id="020" x="28155.0" y="2392.0" curvePoint="false"/>
 <arcpath id="021" x="6335.0" y="2392.0" curvePoint="false"/>
 <arcpath id="022" x="6335.0" y="2452.0" curvePoint="false"/>
 <arcpath id="023" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.begin to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" source="Back.DefenderTask.begin" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25333.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="25326.333333333332" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="25695.0" y="202.0" curvePoint="false"/>
 <arcpath id="003" x="25695.0" y="256.0" curvePoint="false"/>
 <arcpath id="004" x="26079.0" y="352.0" curvePoint="false"/>
 <arcpath id="005" x="26079.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" source="NOT_Back.DefHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5976.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5983.2" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="5983.2" y="1958.0" curvePoint="false"/>
 <arcpath id="003" x="26341.0" y="1958.0" curvePoint="false"/>
 <arcpath id="004" x="26341.0" y="1906.0" curvePoint="false"/>
 <arcpath id="005" x="26341.0" y="1852.0" curvePoint="false"/>
 <arcpath id="006" x="26341.0" y="1772.0" curvePoint="false"/>
 <arcpath id="007" x="27269.0" y="1772.0" curvePoint="false"/>
 <arcpath id="008" x="27269.0" y="1756.0" curvePoint="false"/>
 <arcpath id="009" x="27269.0" y="1702.0" curvePoint="false"/>
 <arcpath id="010" x="27355.0" y="1606.0" curvePoint="false"/>
 <arcpath id="011" x="27355.0" y="1552.0" curvePoint="false"/>
 <arcpath id="012" x="27355.0" y="1456.0" curvePoint="false"/>
 <arcpath id="013" x="27355.0" y="1402.0" curvePoint="false"/>
 <arcpath id="014" x="27355.0" y="1306.0" curvePoint="false"/>
 <arcpath id="015" x="27355.0" y="1252.0" curvePoint="false"/>
 <arcpath id="016" x="25675.0" y="1156.0" curvePoint="false"/>
 <arcpath id="017" x="25675.0" y="1102.0" curvePoint="false"/>
 <arcpath id="018" x="25625.0" y="1006.0" curvePoint="false"/>
 <arcpath id="019" x="25625.0" y="952.0" curvePoint="false"/>
 <arcpath id="020" x="25380.0" y="856.0" curvePoint="false"/>
 <arcpath id="021" x="25380.0" y="802.0" curvePoint="false"/>
 <arcpath id="022" x="25947.0" y="706.0" curvePoint="false"/>
 <arcpath id="023" x="25947.0" y="652.0" curvePoint="false"/>
 <arcpath id="024" x="26375.0" y="556.0" curvePoint="false"/>
 <arcpath id="025" x="26375.0" y="502.0" curvePoint="false"/>
 <arcpath id="026" x="26076.0" y="406.0" curvePoint="false"/>
 <arcpath id="027" x="26079.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" source="NOT_Keeper.GKHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6329.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="6329.0" y="2384.0" curvePoint="false"/>
 <arcpath id="003" x="28055.0" y="2384.0" curvePoint="false"/>
 <arcpath id="004" x="28055.0" y="2356.0" curvePoint="false"/>
 <arcpath id="005" x="28055.0" y="2302.0" curvePoint="false"/>
 <arcpath id="006" x="28055.0" y="2206.0" curvePoint="false"/>
 <arcpath id="007" x="28055.0" y="2152.0" curvePoint="false"/>
 <arcpath id="008" x="28055.0" y="2056.0" curvePoint="false"/>
 <arcpath id="009" x="28055.0" y="2002.0" curvePoint="false"/>
 <arcpath id="010" x="28635.0" y="1906.0" curvePoint="false"/>
 <arcpath id="011" x="28635.0" y="1852.0" curvePoint="false"/>
 <arcpath id="012" x="28635.0" y="1756.0" curvePoint="false"/>
 <arcpath id="013" x="28635.0" y="1702.0" curvePoint="false"/>
 <arcpath id="014" x="29095.0" y="1606.0" curvePoint="false"/>
 <arcpath id="015" x="29095.0" y="1552.0" curvePoint="false"/>
 <arcpath id="016" x="29095.0" y="1456.0" curvePoint="false"/>
 <arcpath id="017" x="29095.0" y="1402.0" curvePoint="false"/>
 <arcpath id="018" x="29095.0" y="1306.0" curvePoint="false"/>
 <arcpath id="019" x="29095.0" y="1252.0" curvePoint="false"/>
 <arcpath id="020" x="29095.0" y="1156.0" curvePoint="false"/>
 <arcpath id="021" x="29095.0" y="1102.0" curvePoint="false"/>
 <arcpath id="022" x="29555.0" y="1006.0" curvePoint="false"/>
 <arcpath id="023" x="29555.0" y="952.0" curvePoint="false"/>
 <arcpath id="024" x="29555.0" y="856.0" curvePoint="false"/>
 <arcpath id="025" x="29555.0" y="802.0" curvePoint="false"/>
 <arcpath id="026" x="29635.0" y="706.0" curvePoint="false"/>
 <arcpath id="027" x="29635.0" y="652.0" curvePoint="false"/>
 <arcpath id="028" x="29635.0" y="556.0" curvePoint="false"/>
 <arcpath id="029" x="29635.0" y="502.0" curvePoint="false"/>
 <arcpath id="030" x="26088.0" y="406.0" curvePoint="false"/>
 <arcpath id="031" x="26079.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" source="BallInPenaltyArea" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8023.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8023.0" y="1552.0" curvePoint="false"/>
 <arcpath id="002" x="8023.0" y="1464.0" curvePoint="false"/>
 <arcpath id="003" x="27715.0" y="1464.0" curvePoint="false"/>
 <arcpath id="004" x="27715.0" y="1456.0" curvePoint="false"/>
 <arcpath id="005" x="27715.0" y="1402.0" curvePoint="false"/>
 <arcpath id="006" x="27715.0" y="1306.0" curvePoint="false"/>
 <arcpath id="007" x="27715.0" y="1252.0" curvePoint="false"/>
 <arcpath id="008" x="26135.0" y="1156.0" curvePoint="false"/>
 <arcpath id="009" x="26135.0" y="1102.0" curvePoint="false"/>
 <arcpath id="010" x="26495.0" y="1006.0" curvePoint="false"/>
 <arcpath id="011" x="26495.0" y="952.0" curvePoint="false"/>
 <arcpath id="012" x="26118.0" y="856.0" curvePoint="false"/>
 <arcpath id="013" x="26118.0" y="802.0" curvePoint="false"/>
 <arcpath id="014" x="26015.0" y="706.0" curvePoint="false"/>
 <arcpath id="015" x="26015.0" y="652.0" curvePoint="false"/>
 <arcpath id="016" x="26405.0" y="556.0" curvePoint="false"/>
 <arcpath id="017" x="26405.0" y="502.0" curvePoint="false"/>
 <arcpath id="018" x="26082.0" y="406.0" curvePoint="false"/>
 <arcpath id="019" x="26079.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26079.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="26070.0" y="406.0" curvePoint="false"/>
 <arcpath id="002" x="24687.0" y="502.0" curvePoint="false"/>
 <arcpath id="003" x="24687.0" y="525.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea to NOT_Back.DefHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26079.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="26076.0" y="406.0" curvePoint="false"/>
 <arcpath id="002" x="26375.0" y="502.0" curvePoint="false"/>
 <arcpath id="003" x="26375.0" y="556.0" curvePoint="false"/>
 <arcpath id="004" x="25947.0" y="652.0" curvePoint="false"/>
 <arcpath id="005" x="25947.0" y="706.0" curvePoint="false"/>
 <arcpath id="006" x="25380.0" y="802.0" curvePoint="false"/>
 <arcpath id="007" x="25380.0" y="856.0" curvePoint="false"/>
 <arcpath id="008" x="25625.0" y="952.0" curvePoint="false"/>
 <arcpath id="009" x="25625.0" y="1006.0" curvePoint="false"/>
 <arcpath id="010" x="25675.0" y="1102.0" curvePoint="false"/>
 <arcpath id="011" x="25675.0" y="1156.0" curvePoint="false"/>
 <arcpath id="012" x="27355.0" y="1252.0" curvePoint="false"/>
 <arcpath id="013" x="27355.0" y="1306.0" curvePoint="false"/>
 <arcpath id="014" x="27355.0" y="1402.0" curvePoint="false"/>
 <arcpath id="015" x="27355.0" y="1456.0" curvePoint="false"/>
 <arcpath id="016" x="27355.0" y="1552.0" curvePoint="false"/>
 <arcpath id="017" x="27355.0" y="1606.0" curvePoint="false"/>
 <arcpath id="018" x="27269.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="27269.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="27269.0" y="1772.0" curvePoint="false"/>
 <arcpath id="021" x="26341.0" y="1772.0" curvePoint="false"/>
 <arcpath id="022" x="26341.0" y="1852.0" curvePoint="false"/>
 <arcpath id="023" x="26341.0" y="1906.0" curvePoint="false"/>
 <arcpath id="024" x="26341.0" y="1958.0" curvePoint="false"/>
 <arcpath id="025" x="5983.2" y="1958.0" curvePoint="false"/>
 <arcpath id="026" x="5983.2" y="2002.0" curvePoint="false"/>
 <arcpath id="027" x="5976.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea to NOT_Keeper.GKHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26079.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="26088.0" y="406.0" curvePoint="false"/>
 <arcpath id="002" x="29635.0" y="502.0" curvePoint="false"/>
 <arcpath id="003" x="29635.0" y="556.0" curvePoint="false"/>
 <arcpath id="004" x="29635.0" y="652.0" curvePoint="false"/>
 <arcpath id="005" x="29635.0" y="706.0" curvePoint="false"/>
 <arcpath id="006" x="29555.0" y="802.0" curvePoint="false"/>
 <arcpath id="007" x="29555.0" y="856.0" curvePoint="false"/>
 <arcpath id="008" x="29555.0" y="952.0" curvePoint="false"/>
 <arcpath id="009" x="29555.0" y="1006.0" curvePoint="false"/>
 <arcpath id="010" x="29095.0" y="1102.0" curvePoint="false"/>
 <arcpath id="011" x="29095.0" y="1156.0" curvePoint="false"/>
 <arcpath id="012" x="29095.0" y="1252.0" curvePoint="false"/>
 <arcpath id="013" x="29095.0" y="1306.0" curvePoint="false"/>
 <arcpath id="014" x="29095.0" y="1402.0" curvePoint="false"/>
 <arcpath id="015" x="29095.0" y="1456.0" curvePoint="false"/>
 <arcpath id="016" x="29095.0" y="1552.0" curvePoint="false"/>
 <arcpath id="017" x="29095.0" y="1606.0" curvePoint="false"/>
 <arcpath id="018" x="28635.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="28635.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="28635.0" y="1852.0" curvePoint="false"/>
 <arcpath id="021" x="28635.0" y="1906.0" curvePoint="false"/>
 <arcpath id="022" x="28055.0" y="2002.0" curvePoint="false"/>
 <arcpath id="023" x="28055.0" y="2056.0" curvePoint="false"/>
 <arcpath id="024" x="28055.0" y="2152.0" curvePoint="false"/>
 <arcpath id="025" x="28055.0" y="2206.0" curvePoint="false"/>
 <arcpath id="026" x="28055.0" y="2302.0" curvePoint="false"/>
 <arcpath id="027" x="28055.0" y="2356.0" curvePoint="false"/>
 <arcpath id="028" x="28055.0" y="2384.0" curvePoint="false"/>
 <arcpath id="029" x="6329.0" y="2384.0" curvePoint="false"/>
 <arcpath id="030" x="6329.0" y="2452.0" curvePoint="false"/>
 <arcpath id="031" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea to BallInPenaltyArea" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26079.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="26082.0" y="406.0" curvePoint="false"/>
 <arcpath id="002" x="26405.0" y="502.0" curvePoint="false"/>
 <arcpath id="003" x="26405.0" y="556.0" curvePoint="false"/>
 <arcpath id="004" x="26015.0" y="652.0" curvePoint="false"/>
 <arcpath id="005" x="26015.0" y="706.0" curvePoint="false"/>
 <arcpath id="006" x="26118.0" y="802.0" curvePoint="false"/>
 <arcpath id="007" x="26118.0" y="856.0" curvePoint="false"/>
 <arcpath id="008" x="26495.0" y="952.0" curvePoint="false"/>
 <arcpath id="009" x="26495.0" y="1006.0" curvePoint="false"/>
 <arcpath id="010" x="26135.0" y="1102.0" curvePoint="false"/>
 <arcpath id="011" x="26135.0" y="1156.0" curvePoint="false"/>
 <arcpath id="012" x="27715.0" y="1252.0" curvePoint="false"/>
 <arcpath id="013" x="27715.0" y="1306.0" curvePoint="false"/>
 <arcpath id="014" x="27715.0" y="1402.0" curvePoint="false"/>
 <arcpath id="015" x="27715.0" y="1456.0" curvePoint="false"/>
 <arcpath id="016" x="27715.0" y="1464.0" curvePoint="false"/>
 <arcpath id="017" x="8023.0" y="1464.0" curvePoint="false"/>
 <arcpath id="018" x="8023.0" y="1552.0" curvePoint="false"/>
 <arcpath id="019" x="8023.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held to Back.DefenderTask.call.Engage" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held" target="Back.DefenderTask.call.Engage"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24687.0" y="525.0" curvePoint="false"/>
 <arcpath id="001" x="24687.0" y="556.0" curvePoint="false"/>
 <arcpath id="002" x="24659.0" y="652.0" curvePoint="false"/>
 <arcpath id="003" x="24659.0" y="675.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.call.Engage to task.Back.Engage" source="Back.DefenderTask.call.Engage" target="task.Back.Engage"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24659.0" y="675.0" curvePoint="false"/>
 <arcpath id="001" x="24656.0" y="706.0" curvePoint="false"/>
 <arcpath id="002" x="22548.0" y="802.0" curvePoint="false"/>
 <arcpath id="003" x="22548.0" y="825.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.call.Engage to Back.Engage.begin" source="Back.DefenderTask.call.Engage" target="Back.Engage.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24659.0" y="675.0" curvePoint="false"/>
 <arcpath id="001" x="24662.0" y="706.0" curvePoint="false"/>
 <arcpath id="002" x="24935.0" y="802.0" curvePoint="false"/>
 <arcpath id="003" x="24935.0" y="825.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.begin to Back.Engage.start.MarkAttacker" source="Back.Engage.begin" target="Back.Engage.start.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24935.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="24935.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="25089.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="25089.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.start.MarkAttacker to action.Back.MarkAttacker" source="Back.Engage.start.MarkAttacker" target="action.Back.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25089.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="25092.0" y="1006.0" curvePoint="false"/>
 <arcpath id="002" x="25315.0" y="1102.0" curvePoint="false"/>
 <arcpath id="003" x="25315.0" y="1156.0" curvePoint="false"/>
 <arcpath id="004" x="26018.0" y="1252.0" curvePoint="false"/>
 <arcpath id="005" x="26018.0" y="1275.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.start.MarkAttacker to Back.Engage.MarkAttacker.running" source="Back.Engage.start.MarkAttacker" target="Back.Engage.MarkAttacker.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25089.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="25086.0" y="1006.0" curvePoint="false"/>
 <arcpath id="002" x="25035.0" y="1102.0" curvePoint="false"/>
 <arcpath id="003" x="25035.0" y="1156.0" curvePoint="false"/>
 <arcpath id="004" x="25746.0" y="1252.0" curvePoint="false"/>
 <arcpath id="005" x="25746.0" y="1275.0" curvePoint="false"/>
</arc>
<arc id="action.Back.MarkAttacker to Back.Engage.stop.MarkAttacker" source="action.Back.MarkAttacker" target="Back.Engage.stop.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26018.0" y="1275.0" curvePoint="false"/>
 <arcpath id="001" x="26018.0" y="1306.0" curvePoint="false"/>
 <arcpath id="002" x="25400.0" y="1402.0" curvePoint="false"/>
 <arcpath id="003" x="25397.0" y="1425.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.MarkAttacker.running to Back.Engage.stop.MarkAttacker" source="Back.Engage.MarkAttacker.running" target="Back.Engage.stop.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25746.0" y="1275.0" curvePoint="false"/>
 <arcpath id="001" x="25743.0" y="1306.0" curvePoint="false"/>
 <arcpath id="002" x="25394.0" y="1402.0" curvePoint="false"/>
 <arcpath id="003" x="25397.0" y="1425.0" curvePoint="false"/>
</arc>
<arc id="Back.DefMarking to Back.Engage.stop.MarkAttacker" source="Back.DefMarking" target="Back.Engage.stop.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7463.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="7466.0" y="1552.0" curvePoint="false"/>
 <arcpath id="002" x="25394.0" y="1456.0" curvePoint="false"/>
 <arcpath id="003" x="25397.0" y="1425.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.stop.MarkAttacker to Back.Engage.after.MarkAttacker" source="Back.Engage.stop.MarkAttacker" target="Back.Engage.after.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25397.0" y="1425.0" curvePoint="false"/>
 <arcpath id="001" x="25400.0" y="1456.0" curvePoint="false"/>
 <arcpath id="002" x="21815.0" y="1552.0" curvePoint="false"/>
 <arcpath id="003" x="21815.0" y="1606.0" curvePoint="false"/>
 <arcpath id="004" x="23430.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="23433.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.stop.MarkAttacker to Back.DefMarking" source="Back.Engage.stop.MarkAttacker" target="Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25397.0" y="1425.0" curvePoint="false"/>
 <arcpath id="001" x="25394.0" y="1456.0" curvePoint="false"/>
 <arcpath id="002" x="7466.0" y="1552.0" curvePoint="false"/>
 <arcpath id="003" x="7463.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="action.Back.MarkAttacker to Back.Engage.stop.MarkAttacker_2" source="action.Back.MarkAttacker" target="Back.Engage.stop.MarkAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26018.0" y="1275.0" curvePoint="false"/>
 <arcpath id="001" x="26024.0" y="1306.0" curvePoint="false"/>
 <arcpath id="002" x="25972.0" y="1402.0" curvePoint="false"/>
 <arcpath id="003" x="25969.0" y="1425.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.MarkAttacker.running to Back.Engage.stop.MarkAttacker_2" source="Back.Engage.MarkAttacker.running" target="Back.Engage.stop.MarkAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25746.0" y="1275.0" curvePoint="false"/>
 <arcpath id="001" x="25749.0" y="1306.0" curvePoint="false"/>
 <arcpath id="002" x="25966.0" y="1402.0" curvePoint="false"/>
 <arcpath id="003" x="25969.0" y="1425.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to Back.Engage.stop.MarkAttacker_2" source="NOT_BallInPenaltyArea" target="Back.Engage.stop.MarkAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8190.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8187.0" y="1552.0" curvePoint="false"/>
 <arcpath id="002" x="25966.0" y="1456.0" curvePoint="false"/>
 <arcpath id="003" x="25969.0" y="1425.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.stop.MarkAttacker_2 to Back.Engage.after.MarkAttacker" source="Back.Engage.stop.MarkAttacker_2" target="Back.Engage.after.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25969.0" y="1425.0" curvePoint="false"/>
 <arcpath id="001" x="25972.0" y="1456.0" curvePoint="false"/>
 <arcpath id="002" x="22895.0" y="1552.0" curvePoint="false"/>
 <arcpath id="003" x="22895.0" y="1606.0" curvePoint="false"/>
 <arcpath id="004" x="23436.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="23433.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.stop.MarkAttacker_2 to NOT_BallInPenaltyArea" source="Back.Engage.stop.MarkAttacker_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25969.0" y="1425.0" curvePoint="false"/>
 <arcpath id="001" x="25966.0" y="1456.0" curvePoint="false"/>
 <arcpath id="002" x="8187.0" y="1552.0" curvePoint="false"/>
 <arcpath id="003" x="8190.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.after.MarkAttacker to Back.Engage.start.TackleAttacker" source="Back.Engage.after.MarkAttacker" target="Back.Engage.start.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="23433.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="23433.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="23433.0" y="1852.0" curvePoint="false"/>
 <arcpath id="003" x="23433.0" y="1875.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.start.TackleAttacker to action.Back.TackleAttacker" source="Back.Engage.start.TackleAttacker" target="action.Back.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="23433.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="23436.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="24595.0" y="2002.0" curvePoint="false"/>
 <arcpath id="003" x="24595.0" y="2056.0" curvePoint="false"/>
 <arcpath id="004" x="25188.0" y="2152.0" curvePoint="false"/>
 <arcpath id="005" x="25188.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.start.TackleAttacker to Back.Engage.TackleAttacker.running" source="Back.Engage.start.TackleAttacker" target="Back.Engage.TackleAttacker.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="23433.0" y="1875.0" curvePoint="false"/>
 <arcpath id="001" x="23430.0" y="1906.0" curvePoint="false"/>
 <arcpath id="002" x="22815.0" y="2002.0" curvePoint="false"/>
 <arcpath id="003" x="22815.0" y="2056.0" curvePoint="false"/>
 <arcpath id="004" x="22833.0" y="2152.0" curvePoint="false"/>
 <arcpath id="005" x="22833.0" y="2175.0" curvePoint="false"/>
</arc>
<arc id="action.Back.TackleAttacker to Back.Engage.stop.TackleAttacker" source="action.Back.TackleAttacker" target="Back.Engage.stop.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25188.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="25188.0" y="2206.0" curvePoint="false"/>
 <arcpath id="002" x="22819.0" y="2302.0" curvePoint="false"/>
 <arcpath id="003" x="22813.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.TackleAttacker.running to Back.Engage.stop.TackleAttacker" source="Back.Engage.TackleAttacker.running" target="Back.Engage.stop.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="22833.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="22830.0" y="2206.0" curvePoint="false"/>
 <arcpath id="002" x="22813.0" y="2302.0" curvePoint="false"/>
 <arcpath id="003" x="22813.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.Engage.stop.TackleAttacker" source="Back.DefHasBall" target="Back.Engage.stop.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5823.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5817.0" y="2056.0" curvePoint="false"/>
 <arcpath id="002" x="3045.0" y="2152.0" curvePoint="false"/>
 <arcpath id="003" x="3045.0" y="2206.0" curvePoint="false"/>
 <arcpath id="004" x="3045.0" y="2210.0" curvePoint="false"/>
 <arcpath id="005" x="22807.0" y="2210.0" curvePoint="false"/>
 <arcpath id="006" x="22807.0" y="2302.0" curvePoint="false"/>
 <arcpath id="007" x="22813.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.stop.TackleAttacker to Back.Engage.end" source="Back.Engage.stop.TackleAttacker" target="Back.Engage.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="22813.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="22813.0" y="2356.0" curvePoint="false"/>
 <arcpath id="002" x="22795.0" y="2452.0" curvePoint="false"/>
 <arcpath id="003" x="22795.0" y="2506.0" curvePoint="false"/>
 <arcpath id="004" x="22990.0" y="2602.0" curvePoint="false"/>
 <arcpath id="005" x="22993.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.stop.TackleAttacker to Back.DefHasBall" source="Back.Engage.stop.TackleAttacker" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="22813.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="22807.0" y="2302.0" curvePoint="false"/>
 <arcpath id="002" x="22807.0" y="2210.0" curvePoint="false"/>
 <arcpath id="003" x="3045.0" y="2210.0" curvePoint="false"/>
 <arcpath id="004" x="3045.0" y="2206.0" curvePoint="false"/>
 <arcpath id="005" x="3045.0" y="2152.0" curvePoint="false"/>
 <arcpath id="006" x="5817.0" y="2056.0" curvePoint="false"/>
 <arcpath id="007" x="5823.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="action.Back.TackleAttacker to Back.Engage.stop.TackleAttacker_2" source="action.Back.TackleAttacker" target="Back.Engage.stop.TackleAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25188.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="25194.0" y="2206.0" curvePoint="false"/>
 <arcpath id="002" x="23084.0" y="2302.0" curvePoint="false"/>
 <arcpath id="003" x="23078.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.TackleAttacker.running to Back.Engage.stop.TackleAttacker_2" source="Back.Engage.TackleAttacker.running" target="Back.Engage.stop.TackleAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="22833.0" y="2175.0" curvePoint="false"/>
 <arcpath id="001" x="22836.0" y="2206.0" curvePoint="false"/>
 <arcpath id="002" x="23078.0" y="2302.0" curvePoint="false"/>
 <arcpath id="003" x="23078.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefMarking to Back.Engage.stop.TackleAttacker_2" source="NOT_Back.DefMarking" target="Back.Engage.stop.TackleAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7616.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="7610.0" y="1606.0" curvePoint="false"/>
 <arcpath id="002" x="1925.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1925.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="1925.0" y="1852.0" curvePoint="false"/>
 <arcpath id="005" x="1925.0" y="1906.0" curvePoint="false"/>
 <arcpath id="006" x="3125.0" y="2002.0" curvePoint="false"/>
 <arcpath id="007" x="3125.0" y="2056.0" curvePoint="false"/>
 <arcpath id="008" x="3125.0" y="2152.0" curvePoint="false"/>
 <arcpath id="009" x="3125.0" y="2206.0" curvePoint="false"/>
 <arcpath id="010" x="3125.0" y="2214.0" curvePoint="false"/>
 <arcpath id="011" x="23072.0" y="2214.0" curvePoint="false"/>
 <arcpath id="012" x="23072.0" y="2302.0" curvePoint="false"/>
 <arcpath id="013" x="23078.0" y="2325.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.stop.TackleAttacker_2 to Back.Engage.end" source="Back.Engage.stop.TackleAttacker_2" target="Back.Engage.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="23078.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="23078.0" y="2356.0" curvePoint="false"/>
 <arcpath id="002" x="22995.0" y="2452.0" curvePoint="false"/>
 <arcpath id="003" x="22995.0" y="2506.0" curvePoint="false"/>
 <arcpath id="004" x="22996.0" y="2602.0" curvePoint="false"/>
 <arcpath id="005" x="22993.0" y="2625.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.stop.TackleAttacker_2 to NOT_Back.DefMarking" source="Back.Engage.stop.TackleAttacker_2" target="NOT_Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="23078.0" y="2325.0" curvePoint="false"/>
 <arcpath id="001" x="23072.0" y="2302.0" curvePoint="false"/>
 <arcpath id="002" x="23072.0" y="2214.0" curvePoint="false"/>
 <arcpath id="003" x="3125.0" y="2214.0" curvePoint="false"/>
 <arcpath id="004" x="3125.0" y="2206.0" curvePoint="false"/>
 <arcpath id="005" x="3125.0" y="2152.0" curvePoint="false"/>
 <arcpath id="006" x="3125.0" y="2056.0" curvePoint="false"/>
 <arcpath id="007" x="3125.0" y="2002.0" curvePoint="false"/>
 <arcpath id="008" x="1925.0" y="1906.0" curvePoint="false"/>
 <arcpath id="009" x="1925.0" y="1852.0" curvePoint="false"/>
 <arcpath id="010" x="1925.0" y="1756.0" curvePoint="false"/>
 <arcpath id="011" x="1925.0" y="1702.0" curvePoint="false"/>
 <arcpath id="012" x="7610.0" y="1606.0" curvePoint="false"/>
 <arcpath id="013" x="7616.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.end to Back.Engage.finish" source="Back.Engage.end" target="Back.Engage.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="22993.0" y="2625.0" curvePoint="false"/>
 <arcpath id="001" x="22993.0" y="2656.0" curvePoint="false"/>
 <arcpath id="002" x="23027.0" y="2752.0" curvePoint="false"/>
 <arcpath id="003" x="23033.0" y="2775.0" curvePoint="false"/>
</arc>
<arc id="task.Back.Engage to Back.Engage.finish" source="task.Back.Engage" target="Back.Engage.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="22548.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="22548.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="22415.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="22415.0" y="1006.0" curvePoint="false"/>
 <arcpath id="004" x="20375.0" y="1102.0" curvePoint="false"/>
 <arcpath id="005" x="20375.0" y="1156.0" curvePoint="false"/>
 <arcpath id="006" x="20449.0" y="1252.0" curvePoint="false"/>
 <arcpath id="007" x="20449.0" y="1306.0" curvePoint="false"/>
 <arcpath id="008" x="20375.0" y="1402.0" curvePoint="false"/>
 <arcpath id="009" x="20375.0" y="1456.0" curvePoint="false"/>
 <arcpath id="010" x="21575.0" y="1552.0" curvePoint="false"/>
 <arcpath id="011" x="21575.0" y="1606.0" curvePoint="false"/>
 <arcpath id="012" x="21695.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="21695.0" y="1756.0" curvePoint="false"/>
 <arcpath id="014" x="21695.0" y="1852.0" curvePoint="false"/>
 <arcpath id="015" x="21695.0" y="1906.0" curvePoint="false"/>
 <arcpath id="016" x="22895.0" y="2002.0" curvePoint="false"/>
 <arcpath id="017" x="22895.0" y="2056.0" curvePoint="false"/>
 <arcpath id="018" x="23101.0" y="2152.0" curvePoint="false"/>
 <arcpath id="019" x="23101.0" y="2206.0" curvePoint="false"/>
 <arcpath id="020" x="23339.0" y="2302.0" curvePoint="false"/>
 <arcpath id="021" x="23339.0" y="2356.0" curvePoint="false"/>
 <arcpath id="022" x="23055.0" y="2452.0" curvePoint="false"/>
 <arcpath id="023" x="23055.0" y="2506.0" curvePoint="false"/>
 <arcpath id="024" x="23128.0" y="2602.0" curvePoint="false"/>
 <arcpath id="025" x="23128.0" y="2656.0" curvePoint="false"/>
 <arcpath id="026" x="23033.0" y="2752.0" curvePoint="false"/>
 <arcpath id="027" x="23033.0" y="2775.0" curvePoint="false"/>
</arc>
<arc id="Back.Engage.finish to Back.DefenderTask.begin" source="Back.Engage.finish" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="23033.0" y="2775.0" curvePoint="false"/>
 <arcpath id="001" x="23039.0" y="2752.0" curvePoint="false"/>
 <arcpath id="002" x="31185.0" y="2656.0" curvePoint="false"/>
 <arcpath id="003" x="31185.0" y="2602.0" curvePoint="false"/>
 <arcpath id="004" x="31185.0" y="2506.0" curvePoint="false"/>
 <arcpath id="005" x="31185.0" y="2452.0" curvePoint="false"/>
 <arcpath id="006" x="31185.0" y="2356.0" curvePoint="false"/>
 <arcpath id="007" x="31185.0" y="2302.0" curvePoint="false"/>
 <arcpath id="008" x="31185.0" y="2206.0" curvePoint="false"/>
 <arcpath id="009" x="31185.0" y="2152.0" curvePoint="false"/>
 <arcpath id="010" x="31185.0" y="2056.0" curvePoint="false"/>
 <arcpath id="011" x="31185.0" y="2002.0" curvePoint="false"/>
 <arcpath id="012" x="31185.0" y="1906.0" curvePoint="false"/>
 <arcpath id="013" x="31185.0" y="1852.0" curvePoint="false"/>
 <arcpath id="014" x="31185.0" y="1756.0" curvePoint="false"/>
 <arcpath id="015" x="31185.0" y="1702.0" curvePoint="false"/>
 <arcpath id="016" x="31185.0" y="1606.0" curvePoint="false"/>
 <arcpath id="017" x="31185.0" y="1552.0" curvePoint="false"/>
 <arcpath id="018" x="31185.0" y="1456.0" curvePoint="false"/>
 <arcpath id="019" x="31185.0" y="1402.0" curvePoint="false"/>
 <arcpath id="020" x="31185.0" y="1306.0" curvePoint="false"/>
 <arcpath id="021" x="31185.0" y="1252.0" curvePoint="false"/>
 <arcpath id="022" x="31185.0" y="1156.0" curvePoint="false"/>
 <arcpath id="023" x="31185.0" y="1102.0" curvePoint="false"/>
 <arcpath id="024" x="31185.0" y="1006.0" curvePoint="false"/>
 <arcpath id="025" x="31185.0" y="952.0" curvePoint="false"/>
 <arcpath id="026" x="31185.0" y="856.0" curvePoint="false"/>
 <arcpath id="027" x="31185.0" y="802.0" curvePoint="false"/>
 <arcpath id="028" x="31185.0" y="706.0" curvePoint="false"/>
 <arcpath id="029" x="31185.0" y="652.0" curvePoint="false"/>
 <arcpath id="030" x="31185.0" y="556.0" curvePoint="false"/>
 <arcpath id="031" x="31185.0" y="502.0" curvePoint="false"/>
 <arcpath id="032" x="31185.0" y="406.0" curvePoint="false"/>
 <arcpath id="033" x="31185.0" y="352.0" curvePoint="false"/>
 <arcpath id="034" x="31185.0" y="256.0" curvePoint="false"/>
 <arcpath id="035" x="31185.0" y="202.0" curvePoint="false"/>
 <arcpath id="036" x="31185.0" y="126.0" curvePoint="false"/>
 <arcpath id="037" x="25342.333333333332" y="126.0" curvePoint="false"/>
 <arcpath id="038" x="25342.333333333332" y="106.0" curvePoint="false"/>
 <arcpath id="039" x="25333.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.begin to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" source="Back.DefenderTask.begin" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25333.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="25329.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="25735.0" y="202.0" curvePoint="false"/>
 <arcpath id="003" x="25735.0" y="256.0" curvePoint="false"/>
 <arcpath id="004" x="26659.0" y="352.0" curvePoint="false"/>
 <arcpath id="005" x="26659.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" source="NOT_Back.DefHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5976.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5988.0" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="5988.0" y="1962.0" curvePoint="false"/>
 <arcpath id="003" x="26351.0" y="1962.0" curvePoint="false"/>
 <arcpath id="004" x="26351.0" y="1906.0" curvePoint="false"/>
 <arcpath id="005" x="26351.0" y="1852.0" curvePoint="false"/>
 <arcpath id="006" x="26351.0" y="1776.0" curvePoint="false"/>
 <arcpath id="007" x="27279.0" y="1776.0" curvePoint="false"/>
 <arcpath id="008" x="27279.0" y="1756.0" curvePoint="false"/>
 <arcpath id="009" x="27279.0" y="1702.0" curvePoint="false"/>
 <arcpath id="010" x="27655.0" y="1606.0" curvePoint="false"/>
 <arcpath id="011" x="27655.0" y="1552.0" curvePoint="false"/>
 <arcpath id="012" x="27655.0" y="1456.0" curvePoint="false"/>
 <arcpath id="013" x="27655.0" y="1402.0" curvePoint="false"/>
 <arcpath id="014" x="27655.0" y="1306.0" curvePoint="false"/>
 <arcpath id="015" x="27655.0" y="1252.0" curvePoint="false"/>
 <arcpath id="016" x="25975.0" y="1156.0" curvePoint="false"/>
 <arcpath id="017" x="25975.0" y="1102.0" curvePoint="false"/>
 <arcpath id="018" x="26133.0" y="1006.0" curvePoint="false"/>
 <arcpath id="019" x="26133.0" y="952.0" curvePoint="false"/>
 <arcpath id="020" x="26108.0" y="856.0" curvePoint="false"/>
 <arcpath id="021" x="26108.0" y="802.0" curvePoint="false"/>
 <arcpath id="022" x="25975.0" y="706.0" curvePoint="false"/>
 <arcpath id="023" x="25975.0" y="652.0" curvePoint="false"/>
 <arcpath id="024" x="26395.0" y="556.0" curvePoint="false"/>
 <arcpath id="025" x="26395.0" y="502.0" curvePoint="false"/>
 <arcpath id="026" x="26662.0" y="406.0" curvePoint="false"/>
 <arcpath id="027" x="26659.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" source="NOT_Keeper.GKHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6323.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6326.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="6326.0" y="2380.0" curvePoint="false"/>
 <arcpath id="003" x="27815.0" y="2380.0" curvePoint="false"/>
 <arcpath id="004" x="27815.0" y="2356.0" curvePoint="false"/>
 <arcpath id="005" x="27815.0" y="2302.0" curvePoint="false"/>
 <arcpath id="006" x="27675.0" y="2206.0" curvePoint="false"/>
 <arcpath id="007" x="27675.0" y="2152.0" curvePoint="false"/>
 <arcpath id="008" x="27675.0" y="2056.0" curvePoint="false"/>
 <arcpath id="009" x="27675.0" y="2002.0" curvePoint="false"/>
 <arcpath id="010" x="27995.0" y="1906.0" curvePoint="false"/>
 <arcpath id="011" x="27995.0" y="1852.0" curvePoint="false"/>
 <arcpath id="012" x="28355.0" y="1756.0" curvePoint="false"/>
 <arcpath id="013" x="28355.0" y="1702.0" curvePoint="false"/>
 <arcpath id="014" x="28795.0" y="1606.0" curvePoint="false"/>
 <arcpath id="015" x="28795.0" y="1552.0" curvePoint="false"/>
 <arcpath id="016" x="28795.0" y="1456.0" curvePoint="false"/>
 <arcpath id="017" x="28795.0" y="1402.0" curvePoint="false"/>
 <arcpath id="018" x="28795.0" y="1306.0" curvePoint="false"/>
 <arcpath id="019" x="28795.0" y="1252.0" curvePoint="false"/>
 <arcpath id="020" x="28915.0" y="1156.0" curvePoint="false"/>
 <arcpath id="021" x="28915.0" y="1102.0" curvePoint="false"/>
 <arcpath id="022" x="29375.0" y="1006.0" curvePoint="false"/>
 <arcpath id="023" x="29375.0" y="952.0" curvePoint="false"/>
 <arcpath id="024" x="29375.0" y="856.0" curvePoint="false"/>
 <arcpath id="025" x="29375.0" y="802.0" curvePoint="false"/>
 <arcpath id="026" x="29455.0" y="706.0" curvePoint="false"/>
 <arcpath id="027" x="29455.0" y="652.0" curvePoint="false"/>
 <arcpath id="028" x="29455.0" y="556.0" curvePoint="false"/>
 <arcpath id="029" x="29455.0" y="502.0" curvePoint="false"/>
 <arcpath id="030" x="26668.0" y="406.0" curvePoint="false"/>
 <arcpath id="031" x="26659.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" source="NOT_BallInPenaltyArea" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8190.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8193.0" y="1552.0" curvePoint="false"/>
 <arcpath id="002" x="8193.0" y="1460.0" curvePoint="false"/>
 <arcpath id="003" x="27615.0" y="1460.0" curvePoint="false"/>
 <arcpath id="004" x="27615.0" y="1456.0" curvePoint="false"/>
 <arcpath id="005" x="27615.0" y="1402.0" curvePoint="false"/>
 <arcpath id="006" x="27615.0" y="1306.0" curvePoint="false"/>
 <arcpath id="007" x="27615.0" y="1252.0" curvePoint="false"/>
 <arcpath id="008" x="25935.0" y="1156.0" curvePoint="false"/>
 <arcpath id="009" x="25935.0" y="1102.0" curvePoint="false"/>
 <arcpath id="010" x="25635.0" y="1006.0" curvePoint="false"/>
 <arcpath id="011" x="25635.0" y="952.0" curvePoint="false"/>
 <arcpath id="012" x="25903.0" y="856.0" curvePoint="false"/>
 <arcpath id="013" x="25903.0" y="802.0" curvePoint="false"/>
 <arcpath id="014" x="25957.0" y="706.0" curvePoint="false"/>
 <arcpath id="015" x="25957.0" y="652.0" curvePoint="false"/>
 <arcpath id="016" x="26385.0" y="556.0" curvePoint="false"/>
 <arcpath id="017" x="26385.0" y="502.0" curvePoint="false"/>
 <arcpath id="018" x="26656.0" y="406.0" curvePoint="false"/>
 <arcpath id="019" x="26659.0" y="375.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26659.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="26650.0" y="406.0" curvePoint="false"/>
 <arcpath id="002" x="25750.0" y="502.0" curvePoint="false"/>
 <arcpath id="003" x="25750.0" y="525.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea to NOT_Back.DefHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26659.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="26662.0" y="406.0" curvePoint="false"/>
 <arcpath id="002" x="26395.0" y="502.0" curvePoint="false"/>
 <arcpath id="003" x="26395.0" y="556.0" curvePoint="false"/>
 <arcpath id="004" x="25975.0" y="652.0" curvePoint="false"/>
 <arcpath id="005" x="25975.0" y="706.0" curvePoint="false"/>
 <arcpath id="006" x="26108.0" y="802.0" curvePoint="false"/>
 <arcpath id="007" x="26108.0" y="856.0" curvePoint="false"/>
 <arcpath id="008" x="26133.0" y="952.0" curvePoint="false"/>
 <arcpath id="009" x="26133.0" y="1006.0" curvePoint="false"/>
 <arcpath id="010" x="25975.0" y="1102.0" curvePoint="false"/>
 <arcpath id="011" x="25975.0" y="1156.0" curvePoint="false"/>
 <arcpath id="012" x="27655.0" y="1252.0" curvePoint="false"/>
 <arcpath id="013" x="27655.0" y="1306.0" curvePoint="false"/>
 <arcpath id="014" x="27655.0" y="1402.0" curvePoint="false"/>
 <arcpath id="015" x="27655.0" y="1456.0" curvePoint="false"/>
 <arcpath id="016" x="27655.0" y="1552.0" curvePoint="false"/>
 <arcpath id="017" x="27655.0" y="1606.0" curvePoint="false"/>
 <arcpath id="018" x="27279.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="27279.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="27279.0" y="1776.0" curvePoint="false"/>
 <arcpath id="021" x="26351.0" y="1776.0" curvePoint="false"/>
 <arcpath id="022" x="26351.0" y="1852.0" curvePoint="false"/>
 <arcpath id="023" x="26351.0" y="1906.0" curvePoint="false"/>
 <arcpath id="024" x="26351.0" y="1962.0" curvePoint="false"/>
 <arcpath id="025" x="5988.0" y="1962.0" curvePoint="false"/>
 <arcpath id="026" x="5988.0" y="2002.0" curvePoint="false"/>
 <arcpath id="027" x="5976.0" y="2025.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea to NOT_Keeper.GKHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26659.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="26668.0" y="406.0" curvePoint="false"/>
 <arcpath id="002" x="29455.0" y="502.0" curvePoint="false"/>
 <arcpath id="003" x="29455.0" y="556.0" curvePoint="false"/>
 <arcpath id="004" x="29455.0" y="652.0" curvePoint="false"/>
 <arcpath id="005" x="29455.0" y="706.0" curvePoint="false"/>
 <arcpath id="006" x="29375.0" y="802.0" curvePoint="false"/>
 <arcpath id="007" x="29375.0" y="856.0" curvePoint="false"/>
 <arcpath id="008" x="29375.0" y="952.0" curvePoint="false"/>
 <arcpath id="009" x="29375.0" y="1006.0" curvePoint="false"/>
 <arcpath id="010" x="28915.0" y="1102.0" curvePoint="false"/>
 <arcpath id="011" x="28915.0" y="1156.0" curvePoint="false"/>
 <arcpath id="012" x="28795.0" y="1252.0" curvePoint="false"/>
 <arcpath id="013" x="28795.0" y="1306.0" curvePoint="false"/>
 <arcpath id="014" x="28795.0" y="1402.0" curvePoint="false"/>
 <arcpath id="015" x="28795.0" y="1456.0" curvePoint="false"/>
 <arcpath id="016" x="28795.0" y="1552.0" curvePoint="false"/>
 <arcpath id="017" x="28795.0" y="1606.0" curvePoint="false"/>
 <arcpath id="018" x="28355.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="28355.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="27995.0" y="1852.0" curvePoint="false"/>
 <arcpath id="021" x="27995.0" y="1906.0" curvePoint="false"/>
 <arcpath id="022" x="27675.0" y="2002.0" curvePoint="false"/>
 <arcpath id="023" x="27675.0" y="2056.0" curvePoint="false"/>
 <arcpath id="024" x="27675.0" y="2152.0" curvePoint="false"/>
 <arcpath id="025" x="27675.0" y="2206.0" curvePoint="false"/>
 <arcpath id="026" x="27815.0" y="2302.0" curvePoint="false"/>
 <arcpath id="027" x="27815.0" y="2356.0" curvePoint="false"/>
 <arcpath id="028" x="27815.0" y="2380.0" curvePoint="false"/>
 <arcpath id="029" x="6326.0" y="2380.0" curvePoint="false"/>
 <arcpath id="030" x="6326.0" y="2452.0" curvePoint="false"/>
 <arcpath id="031" x="6323.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea to NOT_BallInPenaltyArea" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="26659.0" y="375.0" curvePoint="false"/>
 <arcpath id="001" x="26656.0" y="406.0" curvePoint="false"/>
 <arcpath id="002" x="26385.0" y="502.0" curvePoint="false"/>
 <arcpath id="003" x="26385.0" y="556.0" curvePoint="false"/>
 <arcpath id="004" x="25957.0" y="652.0" curvePoint="false"/>
 <arcpath id="005" x="25957.0" y="706.0" curvePoint="false"/>
 <arcpath id="006" x="25903.0" y="802.0" curvePoint="false"/>
 <arcpath id="007" x="25903.0" y="856.0" curvePoint="false"/>
 <arcpath id="008" x="25635.0" y="952.0" curvePoint="false"/>
 <arcpath id="009" x="25635.0" y="1006.0" curvePoint="false"/>
 <arcpath id="010" x="25935.0" y="1102.0" curvePoint="false"/>
 <arcpath id="011" x="25935.0" y="1156.0" curvePoint="false"/>
 <arcpath id="012" x="27615.0" y="1252.0" curvePoint="false"/>
 <arcpath id="013" x="27615.0" y="1306.0" curvePoint="false"/>
 <arcpath id="014" x="27615.0" y="1402.0" curvePoint="false"/>
 <arcpath id="015" x="27615.0" y="1456.0" curvePoint="false"/>
 <arcpath id="016" x="27615.0" y="1460.0" curvePoint="false"/>
 <arcpath id="017" x="8193.0" y="1460.0" curvePoint="false"/>
 <arcpath id="018" x="8193.0" y="1552.0" curvePoint="false"/>
 <arcpath id="019" x="8190.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held to Back.DefenderTask.start.HoldZone" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held" target="Back.DefenderTask.start.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25750.0" y="525.0" curvePoint="false"/>
 <arcpath id="001" x="25750.0" y="556.0" curvePoint="false"/>
 <arcpath id="002" x="25693.0" y="652.0" curvePoint="false"/>
 <arcpath id="003" x="25693.0" y="675.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.start.HoldZone to action.Back.HoldZone" source="Back.DefenderTask.start.HoldZone" target="action.Back.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25693.0" y="675.0" curvePoint="false"/>
 <arcpath id="001" x="25696.0" y="706.0" curvePoint="false"/>
 <arcpath id="002" x="25733.0" y="802.0" curvePoint="false"/>
 <arcpath id="003" x="25733.0" y="825.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.start.HoldZone to Back.DefenderTask.HoldZone.running" source="Back.DefenderTask.start.HoldZone" target="Back.DefenderTask.HoldZone.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25693.0" y="675.0" curvePoint="false"/>
 <arcpath id="001" x="25690.0" y="706.0" curvePoint="false"/>
 <arcpath id="002" x="25102.0" y="802.0" curvePoint="false"/>
 <arcpath id="003" x="25102.0" y="825.0" curvePoint="false"/>
</arc>
<arc id="action.Back.HoldZone to Back.DefenderTask.stop.HoldZone" source="action.Back.HoldZone" target="Back.DefenderTask.stop.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25733.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="25742.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="28153.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="28153.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.HoldZone.running to Back.DefenderTask.stop.HoldZone" source="Back.DefenderTask.HoldZone.running" target="Back.DefenderTask.stop.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25102.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="25108.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="28147.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="28153.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Back.DefenderTask.stop.HoldZone" source="BallInPenaltyArea" target="Back.DefenderTask.stop.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8023.0" y="1575.0" curvePoint="false"/>
 <arcpath id="001" x="8029.0" y="1552.0" curvePoint="false"/>
 <arcpath id="002" x="8029.0" y="1468.0" curvePoint="false"/>
 <arcpath id="003" x="27755.0" y="1468.0" curvePoint="false"/>
 <arcpath id="004" x="27755.0" y="1456.0" curvePoint="false"/>
 <arcpath id="005" x="27755.0" y="1402.0" curvePoint="false"/>
 <arcpath id="006" x="27755.0" y="1306.0" curvePoint="false"/>
 <arcpath id="007" x="27755.0" y="1252.0" curvePoint="false"/>
 <arcpath id="008" x="27875.0" y="1156.0" curvePoint="false"/>
 <arcpath id="009" x="27875.0" y="1102.0" curvePoint="false"/>
 <arcpath id="010" x="28153.0" y="1006.0" curvePoint="false"/>
 <arcpath id="011" x="28153.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.stop.HoldZone to Back.DefenderTask.begin" source="Back.DefenderTask.stop.HoldZone" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="28153.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="28159.0" y="952.0" curvePoint="false"/>
 <arcpath id="002" x="29924.0" y="856.0" curvePoint="false"/>
 <arcpath id="003" x="29924.0" y="802.0" curvePoint="false"/>
 <arcpath id="004" x="29924.0" y="706.0" curvePoint="false"/>
 <arcpath id="005" x="29924.0" y="652.0" curvePoint="false"/>
 <arcpath id="006" x="29924.0" y="556.0" curvePoint="false"/>
 <arcpath id="007" x="29924.0" y="502.0" curvePoint="false"/>
 <arcpath id="008" x="29924.0" y="406.0" curvePoint="false"/>
 <arcpath id="009" x="29924.0" y="352.0" curvePoint="false"/>
 <arcpath id="010" x="29924.0" y="256.0" curvePoint="false"/>
 <arcpath id="011" x="29924.0" y="202.0" curvePoint="false"/>
 <arcpath id="012" x="29924.0" y="114.0" curvePoint="false"/>
 <arcpath id="013" x="25334.333333333332" y="114.0" curvePoint="false"/>
 <arcpath id="014" x="25334.333333333332" y="106.0" curvePoint="false"/>
 <arcpath id="015" x="25333.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.stop.HoldZone to BallInPenaltyArea" source="Back.DefenderTask.stop.HoldZone" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="28153.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="28153.0" y="1006.0" curvePoint="false"/>
 <arcpath id="002" x="27875.0" y="1102.0" curvePoint="false"/>
 <arcpath id="003" x="27875.0" y="1156.0" curvePoint="false"/>
 <arcpath id="004" x="27755.0" y="1252.0" curvePoint="false"/>
 <arcpath id="005" x="27755.0" y="1306.0" curvePoint="false"/>
 <arcpath id="006" x="27755.0" y="1402.0" curvePoint="false"/>
 <arcpath id="007" x="27755.0" y="1456.0" curvePoint="false"/>
 <arcpath id="008" x="27755.0" y="1468.0" curvePoint="false"/>
 <arcpath id="009" x="8029.0" y="1468.0" curvePoint="false"/>
 <arcpath id="010" x="8029.0" y="1552.0" curvePoint="false"/>
 <arcpath id="011" x="8023.0" y="1575.0" curvePoint="false"/>
</arc>
<arc id="action.Back.HoldZone to Back.DefenderTask.stop.HoldZone_2" source="action.Back.HoldZone" target="Back.DefenderTask.stop.HoldZone_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25733.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="25730.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="22443.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="22443.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.HoldZone.running to Back.DefenderTask.stop.HoldZone_2" source="Back.DefenderTask.HoldZone.running" target="Back.DefenderTask.stop.HoldZone_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25102.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="25096.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="22437.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="22443.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Back.DefenderTask.stop.HoldZone_2" source="Keeper.GKHasBall" target="Back.DefenderTask.stop.HoldZone_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6163.0" y="2475.0" curvePoint="false"/>
 <arcpath id="001" x="6160.0" y="2452.0" curvePoint="false"/>
 <arcpath id="002" x="6160.0" y="2368.0" curvePoint="false"/>
 <arcpath id="003" x="25811.0" y="2368.0" curvePoint="false"/>
 <arcpath id="004" x="25811.0" y="2356.0" curvePoint="false"/>
 <arcpath id="005" x="25811.0" y="2302.0" curvePoint="false"/>
 <arcpath id="006" x="25455.0" y="2206.0" curvePoint="false"/>
 <arcpath id="007" x="25455.0" y="2152.0" curvePoint="false"/>
 <arcpath id="008" x="24975.0" y="2056.0" curvePoint="false"/>
 <arcpath id="009" x="24975.0" y="2002.0" curvePoint="false"/>
 <arcpath id="010" x="24719.0" y="1906.0" curvePoint="false"/>
 <arcpath id="011" x="24719.0" y="1852.0" curvePoint="false"/>
 <arcpath id="012" x="24339.0" y="1756.0" curvePoint="false"/>
 <arcpath id="013" x="24339.0" y="1702.0" curvePoint="false"/>
 <arcpath id="014" x="23195.0" y="1606.0" curvePoint="false"/>
 <arcpath id="015" x="23195.0" y="1552.0" curvePoint="false"/>
 <arcpath id="016" x="22415.0" y="1456.0" curvePoint="false"/>
 <arcpath id="017" x="22415.0" y="1402.0" curvePoint="false"/>
 <arcpath id="018" x="22415.0" y="1306.0" curvePoint="false"/>
 <arcpath id="019" x="22415.0" y="1252.0" curvePoint="false"/>
 <arcpath id="020" x="22415.0" y="1156.0" curvePoint="false"/>
 <arcpath id="021" x="22415.0" y="1102.0" curvePoint="false"/>
 <arcpath id="022" x="22443.0" y="1006.0" curvePoint="false"/>
 <arcpath id="023" x="22443.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.stop.HoldZone_2 to Back.DefenderTask.begin" source="Back.DefenderTask.stop.HoldZone_2" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="22443.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="22449.0" y="952.0" curvePoint="false"/>
 <arcpath id="002" x="29934.0" y="856.0" curvePoint="false"/>
 <arcpath id="003" x="29934.0" y="802.0" curvePoint="false"/>
 <arcpath id="004" x="29934.0" y="706.0" curvePoint="false"/>
 <arcpath id="005" x="29934.0" y="652.0" curvePoint="false"/>
 <arcpath id="006" x="29934.0" y="556.0" curvePoint="false"/>
 <arcpath id="007" x="29934.0" y="502.0" curvePoint="false"/>
 <arcpath id="008" x="29934.0" y="406.0" curvePoint="false"/>
 <arcpath id="009" x="29934.0" y="352.0" curvePoint="false"/>
 <arcpath id="010" x="29934.0" y="256.0" curvePoint="false"/>
 <arcpath id="011" x="29934.0" y="202.0" curvePoint="false"/>
 <arcpath id="012" x="29934.0" y="118.0" curvePoint="false"/>
 <arcpath id="013" x="25337.0" y="118.0" curvePoint="false"/>
 <arcpath id="014" x="25337.0" y="106.0" curvePoint="false"/>
 <arcpath id="015" x="25333.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.stop.HoldZone_2 to Keeper.GKHasBall" source="Back.DefenderTask.stop.HoldZone_2" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="22443.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="22443.0" y="1006.0" curvePoint="false"/>
 <arcpath id="002" x="22415.0" y="1102.0" curvePoint="false"/>
 <arcpath id="003" x="22415.0" y="1156.0" curvePoint="false"/>
 <arcpath id="004" x="22415.0" y="1252.0" curvePoint="false"/>
 <arcpath id="005" x="22415.0" y="1306.0" curvePoint="false"/>
 <arcpath id="006" x="22415.0" y="1402.0" curvePoint="false"/>
 <arcpath id="007" x="22415.0" y="1456.0" curvePoint="false"/>
 <arcpath id="008" x="23195.0" y="1552.0" curvePoint="false"/>
 <arcpath id="009" x="23195.0" y="1606.0" curvePoint="false"/>
 <arcpath id="010" x="24339.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="24339.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="24719.0" y="1852.0" curvePoint="false"/>
 <arcpath id="013" x="24719.0" y="1906.0" curvePoint="false"/>
 <arcpath id="014" x="24975.0" y="2002.0" curvePoint="false"/>
 <arcpath id="015" x="24975.0" y="2056.0" curvePoint="false"/>
 <arcpath id="016" x="25455.0" y="2152.0" curvePoint="false"/>
 <arcpath id="017" x="25455.0" y="2206.0" curvePoint="false"/>
 <arcpath id="018" x="25811.0" y="2302.0" curvePoint="false"/>
 <arcpath id="019" x="25811.0" y="2356.0" curvePoint="false"/>
 <arcpath id="020" x="25811.0" y="2368.0" curvePoint="false"/>
 <arcpath id="021" x="6160.0" y="2368.0" curvePoint="false"/>
 <arcpath id="022" x="6160.0" y="2452.0" curvePoint="false"/>
 <arcpath id="023" x="6163.0" y="2475.0" curvePoint="false"/>
</arc>
<arc id="action.Back.HoldZone to Back.DefenderTask.stop.HoldZone_3" source="action.Back.HoldZone" target="Back.DefenderTask.stop.HoldZone_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25733.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="25736.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="24493.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="24493.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.HoldZone.running to Back.DefenderTask.stop.HoldZone_3" source="Back.DefenderTask.HoldZone.running" target="Back.DefenderTask.stop.HoldZone_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="25102.0" y="825.0" curvePoint="false"/>
 <arcpath id="001" x="25102.0" y="856.0" curvePoint="false"/>
 <arcpath id="002" x="24487.0" y="952.0" curvePoint="false"/>
 <arcpath id="003" x="24493.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.DefenderTask.stop.HoldZone_3" source="Back.DefHasBall" target="Back.DefenderTask.stop.HoldZone_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5823.0" y="2025.0" curvePoint="false"/>
 <arcpath id="001" x="5835.0" y="2002.0" curvePoint="false"/>
 <arcpath id="002" x="5835.0" y="1950.0" curvePoint="false"/>
 <arcpath id="003" x="24749.0" y="1950.0" curvePoint="false"/>
 <arcpath id="004" x="24749.0" y="1906.0" curvePoint="false"/>
 <arcpath id="005" x="24749.0" y="1852.0" curvePoint="false"/>
 <arcpath id="006" x="24980.0" y="1756.0" curvePoint="false"/>
 <arcpath id="007" x="24980.0" y="1702.0" curvePoint="false"/>
 <arcpath id="008" x="24195.0" y="1606.0" curvePoint="false"/>
 <arcpath id="009" x="24195.0" y="1552.0" curvePoint="false"/>
 <arcpath id="010" x="25359.0" y="1456.0" curvePoint="false"/>
 <arcpath id="011" x="25359.0" y="1402.0" curvePoint="false"/>
 <arcpath id="012" x="25359.0" y="1306.0" curvePoint="false"/>
 <arcpath id="013" x="25359.0" y="1252.0" curvePoint="false"/>
 <arcpath id="014" x="24875.0" y="1156.0" curvePoint="false"/>
 <arcpath id="015" x="24875.0" y="1102.0" curvePoint="false"/>
 <arcpath id="016" x="24493.0" y="1006.0" curvePoint="false"/>
 <arcpath id="017" x="24493.0" y="975.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.stop.HoldZone_3 to Back.DefenderTask.begin" source="Back.DefenderTask.stop.HoldZone_3" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24493.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="24499.0" y="952.0" curvePoint="false"/>
 <arcpath id="002" x="29944.0" y="856.0" curvePoint="false"/>
 <arcpath id="003" x="29944.0" y="802.0" curvePoint="false"/>
 <arcpath id="004" x="29944.0" y="706.0" curvePoint="false"/>
 <arcpath id="005" x="29944.0" y="652.0" curvePoint="false"/>
 <arcpath id="006" x="29944.0" y="556.0" curvePoint="false"/>
 <arcpath id="007" x="29944.0" y="502.0" curvePoint="false"/>
 <arcpath id="008" x="29944.0" y="406.0" curvePoint="false"/>
 <arcpath id="009" x="29944.0" y="352.0" curvePoint="false"/>
 <arcpath id="010" x="29944.0" y="256.0" curvePoint="false"/>
 <arcpath id="011" x="29944.0" y="202.0" curvePoint="false"/>
 <arcpath id="012" x="29944.0" y="122.0" curvePoint="false"/>
 <arcpath id="013" x="25339.666666666668" y="122.0" curvePoint="false"/>
 <arcpath id="014" x="25339.666666666668" y="106.0" curvePoint="false"/>
 <arcpath id="015" x="25333.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.DefenderTask.stop.HoldZone_3 to Back.DefHasBall" source="Back.DefenderTask.stop.HoldZone_3" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="24493.0" y="975.0" curvePoint="false"/>
 <arcpath id="001" x="24493.0" y="1006.0" curvePoint="false"/>
 <arcpath id="002" x="24875.0" y="1102.0" curvePoint="false"/>
 <arcpath id="003" x="24875.0" y="1156.0" curvePoint="false"/>
 <arcpath id="004" x="25359.0" y="1252.0" curvePoint="false"/>
 <arcpath id="005" x="25359.0" y="1306.0" curvePoint="false"/>
 <arcpath id="006" x="25359.0" y="1402.0" curvePoint="false"/>
 <arcpath id="007" x="25359.0" y="1456.0" curvePoint="false"/>
 <arcpath id="008" x="24195.0" y="1552.0" curvePoint="false"/>
 <arcpath id="009" x="24195.0" y="1606.0" curvePoint="false"/>
 <arcpath id="010" x="24980.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="24980.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="24749.0" y="1852.0" curvePoint="false"/>
 <arcpath id="013" x="24749.0" y="1906.0" curvePoint="false"/>
 <arcpath id="014" x="24749.0" y="1950.0" curvePoint="false"/>
 <arcpath id="015" x="5835.0" y="1950.0" curvePoint="false"/>
 <arcpath id="016" x="5835.0" y="2002.0" curvePoint="false"/>
 <arcpath id="017" x="5823.0" y="2025.0" curvePoint="false"/>
</arc>
</net>
</pnml>
